vtk_module_add_module(DOVR::DirectionalOcclusionRepresentation
  CLASSES vtkDirectionalOcclusionRepresentation)
vtk_module_compile_options(DOVR::DirectionalOcclusionRepresentation
  PRIVATE ${DOVR_WARNING_FLAGS})

paraview_add_server_manager_xmls(
  XMLS DirectionalOcclusionRepresentation.xml)
