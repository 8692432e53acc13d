# Tests against external programs' readers. Each is added only if its dependency is present.

# ParaView opens what VTK's own XML reader opens: read our .vtp files with vtkXMLPolyDataReader.
find_package(VTK COMPONENTS IOXML CommonCore CommonDataModel QUIET)
if(VTK_FOUND)
  add_executable(vtkReadsOurVtp VtkReadsOurVtp.cpp)
  target_link_libraries(vtkReadsOurVtp PRIVATE op_core op_particles op_io ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS vtkReadsOurVtp MODULES ${VTK_LIBRARIES})
  add_test(NAME "io: VTK library reads our vtp" COMMAND vtkReadsOurVtp ${CMAKE_CURRENT_BINARY_DIR}/vtkReadsOurVtp.d)
  set_tests_properties("io: VTK library reads our vtp" PROPERTIES LABELS "fast;integration")

  # and our vorticity grids (.vti) with vtkXMLImageDataReader
  add_executable(vtkReadsOurVti VtkReadsOurVti.cpp)
  target_link_libraries(vtkReadsOurVti PRIVATE op_core op_particles op_io op_functionObjects op_vortex ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS vtkReadsOurVti MODULES ${VTK_LIBRARIES})
  add_test(NAME "io: VTK library reads our vti" COMMAND vtkReadsOurVti ${CMAKE_CURRENT_BINARY_DIR}/vtkReadsOurVti.d)
  set_tests_properties("io: VTK library reads our vti" PROPERTIES LABELS "fast;integration")
endif()
