subgrade_test(io_test
  SOURCES mesh_loader_test.cpp
  LIBS subgrade_io)
