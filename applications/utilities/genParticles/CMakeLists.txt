add_executable(genParticles genParticles.cpp)
target_link_libraries(genParticles PRIVATE oceanParticles)
install(TARGETS genParticles DESTINATION ${OP_INSTALL_BIN})
