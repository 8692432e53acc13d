# Unit tests: one Catch2 executable per library module (test/unit/<module>/*.cpp), every Catch2 test case a ctest
# test labelled "fast" (the edit loop: ./Alltest -fast). Unit tests must stay fast; what takes longer is a tutorial
# validation (test/tutorials, label "tutorial") or a benchmark (test/benchmarks, not a test).
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(op_catch_main STATIC unit/CatchMain.cpp)
target_link_libraries(op_catch_main PUBLIC Catch2::Catch2)

# Modules a module's tests need, in dependency order.
set(OP_TEST_DEPS_core core)
set(OP_TEST_DEPS_particles core particles)
set(OP_TEST_DEPS_io core particles io)
set(OP_TEST_DEPS_functionObjects core particles io functionObjects)
set(OP_TEST_DEPS_fluid core particles io functionObjects fluid)
set(OP_TEST_DEPS_solid core particles io functionObjects solid)
set(OP_TEST_DEPS_vortex core particles io functionObjects vortex)
set(OP_TEST_DEPS_fsi core particles io functionObjects fluid solid fsi)
# The key reference's tests see every module's descriptions.
set(OP_TEST_DEPS_reference core particles io functionObjects fluid solid vortex fsi)

# One Catch2 executable from a module's sources in `folder`, linked with the module and what it needs, its test
# cases discovered as ctest tests named "<prefix><case>" with `label`.
function(op_add_catch_tests exe module folder prefix label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${exe} ${sources})
  foreach(dep IN LISTS OP_TEST_DEPS_${module})
    target_link_libraries(${exe} PRIVATE op_${dep})
  endforeach()
  target_link_libraries(${exe} PRIVATE op_catch_main)
  target_compile_definitions(${exe} PRIVATE OP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" OP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  # Every Catch2 test runs one OpenMP thread: under ctest -j 2 two tests with two threads apiece spin against each
  # other at every parallel region's barrier (the fluid validations took three times as long, 145 s against 36 s for
  # the Poiseuille case; a lone particle's 4 s run with mDBC walls took 246 s under the sanitizers, its thousands of
  # tiny regions each waiting for a thread the other test held).
  catch_discover_tests(${exe} TEST_PREFIX "${prefix}" PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

foreach(module core particles io functionObjects fluid solid vortex fsi reference)
  op_add_catch_tests(unit_${module} ${module} unit/${module} "${module}: " fast)
endforeach()

# The Python tools that validations use get their own checks against exact values.
add_test(NAME "tools: the 2D added-mass boundary elements give the square's 4.754 rho a^2 and radiate the energy their damping takes"
         COMMAND ${CMAKE_SOURCE_DIR}/bin/tools/addedMass2d.py -check)
set_tests_properties("tools: the 2D added-mass boundary elements give the square's 4.754 rho a^2 and radiate the energy their damping takes" PROPERTIES LABELS fast)

# Physics validations written as Catch2 tests (test/unit/<module>/validation/*.cpp): seconds in Release but minutes
# under the sanitizers, so they are labelled "validation" (./Alltest runs them, ./Alltest -fast and -sanitize not).
# Not built where they would not run (OP_BUILD_VALIDATION off: the sanitizer build, whose pass runs "fast" only).
if(OP_BUILD_VALIDATION)
  foreach(module fluid solid vortex)
    op_add_catch_tests(validation_${module} ${module} unit/${module}/validation "${module} validation: " validation)
  endforeach()
endif()

# Solver tests: Catch2 cases that run a solver's binary (its path in OP_<SOLVER>) on small cases in a temporary
# folder, e.g. a restart against the straight run; a second or two each in Release, so labelled "fast".
if(TARGET vortexPlate)
  op_add_catch_tests(solver_vortexPlate vortex solvers/vortexPlate "vortexPlate: " fast)
  target_compile_definitions(solver_vortexPlate PRIVATE OP_VORTEXPLATE="$<TARGET_FILE:vortexPlate>")
  add_dependencies(solver_vortexPlate vortexPlate)
endif()

if(OP_BUILD_VALIDATION AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/CMakeLists.txt)
  add_subdirectory(tutorials)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()
