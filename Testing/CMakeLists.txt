add_subdirectory(Cxx)
add_subdirectory(Soak)
add_subdirectory(Shaders)
add_subdirectory(VTKCompat)
