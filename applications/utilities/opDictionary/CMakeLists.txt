add_executable(opDictionary opDictionary.cpp)
target_link_libraries(opDictionary PRIVATE op_core)
install(TARGETS opDictionary DESTINATION ${OP_INSTALL_BIN})
