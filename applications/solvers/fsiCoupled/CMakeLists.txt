add_executable(fsiCoupled fsiCoupled.cpp)
target_link_libraries(fsiCoupled PRIVATE oceanParticles)
install(TARGETS fsiCoupled DESTINATION ${OP_INSTALL_BIN})
