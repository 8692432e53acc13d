add_executable(deltaSphFluid deltaSphFluid.cpp)
target_link_libraries(deltaSphFluid PRIVATE oceanParticles)
install(TARGETS deltaSphFluid DESTINATION ${OP_INSTALL_BIN})
