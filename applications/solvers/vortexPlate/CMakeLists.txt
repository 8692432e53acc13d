add_executable(vortexPlate vortexPlate.cpp)
target_link_libraries(vortexPlate PRIVATE oceanParticles)
install(TARGETS vortexPlate DESTINATION ${OP_INSTALL_BIN})
