cmake_minimum_required(VERSION 3.22)
project(OceanParticles VERSION 0.1.0 LANGUAGES CXX)

# Build options a user of ./Allwmake sees (Allwmake passes them through).
option(OP_NATIVE "Optimise for the building machine (-march=native)" ON)
option(OP_WERROR "Treat warnings as errors" OFF)
option(OP_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(OP_BUILD_TESTS "Build the unit tests" ON)
# The validations (test/unit/<module>/validation) and the micro-benchmarks: the sanitizer build runs neither.
option(OP_BUILD_VALIDATION "Build the validation tests and the benchmarks" ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the source tree and no working directory in the hash: a fresh clone elsewhere (as CI makes)
  # still hits the cache. Nothing may depend on __FILE__ being absolute (etc/ comes from OP_SOURCE_ETC_DIR).
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
                                  ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)  # zlib inside the .vtp files (VtpWriter.hpp)

add_compile_options(-Wall -Wextra)
# Nothing reads errno after a math call; without this g++ cannot vectorise sqrt in the SPH pair loops.
add_compile_options(-fno-math-errno)
# g++ 12 reports false -Wrestrict/-Wstringop-overflow warnings inside libstdc++'s std::string at -O3 (GCC bugs
# 105329, 105651); they are not in our code and would break -Werror builds.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict -Wno-stringop-overflow)
endif()
if(OP_WERROR)
  add_compile_options(-Werror)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(OP_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
endif()
if(OP_SANITIZE)
  # The sanitizers' instrumentation makes g++ 12 report false -Wmaybe-uninitialized inside libstdc++ (std::regex,
  # std::function) at -O1; the release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# The git hash goes into every banner.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE OP_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT OP_GIT_HASH)
  set(OP_GIT_HASH "unknown")
endif()

set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(OP_INSTALL_BIN bin)
set(OP_INSTALL_LIB lib)

add_subdirectory(libsrc)
add_subdirectory(applications)

if(OP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
