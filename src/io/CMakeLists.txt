# I/O: CSV/VTK writers and readers, packing files, assimp mesh loading, checkpoints (of world
# states: io sits above world).
add_library(subgrade_io STATIC
  mesh_loader.cpp
  output_file.cpp
  vtk_writer.cpp
  vtk_xml.cpp
  checkpoint.cpp
  csv_reader.cpp
  packing_file.cpp
  result_schema.cpp
)
target_link_libraries(subgrade_io PUBLIC subgrade_core subgrade_rheology subgrade_world PRIVATE assimp::assimp)
subgrade_warnings(subgrade_io)
