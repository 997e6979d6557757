# I/O: config files, CSV/VTK/JSON writers, assimp mesh loading, checkpoints.
add_library(subgrade_io STATIC
  mesh_loader.cpp
  output_file.cpp
  vtk_writer.cpp
  vtk_xml.cpp
  checkpoint.cpp
  csv_reader.cpp
)
target_link_libraries(subgrade_io PUBLIC subgrade_core subgrade_rheology PRIVATE assimp::assimp)
subgrade_warnings(subgrade_io)
