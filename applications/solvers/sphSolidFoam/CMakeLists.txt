add_executable(sphSolidFoam sphSolidFoam.cpp)
target_link_libraries(sphSolidFoam PRIVATE oceanParticles)
install(TARGETS sphSolidFoam DESTINATION ${OP_INSTALL_BIN})
