subgrade_test(io_test
  SOURCES mesh_loader_test.cpp vtk_writer_test.cpp vtk_xml_test.cpp checkpoint_test.cpp csv_reader_test.cpp
  LIBS subgrade_io)
