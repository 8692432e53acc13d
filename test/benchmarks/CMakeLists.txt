# Micro-benchmarks: built with the tests, installed, never run by ctest.
add_executable(neighbourSearchBenchmark neighbourSearchBenchmark.cpp)
target_link_libraries(neighbourSearchBenchmark PRIVATE op_core op_particles)
install(TARGETS neighbourSearchBenchmark RUNTIME DESTINATION ${OP_INSTALL_BIN})

add_executable(vortexSummationBenchmark vortexSummationBenchmark.cpp)
target_link_libraries(vortexSummationBenchmark PRIVATE op_core op_particles op_io op_functionObjects op_vortex)
