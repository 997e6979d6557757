subgrade_test(core_test
  SOURCES mesh_test.cpp parallel_test.cpp data_files_test.cpp
  LIBS subgrade_core subgrade_parallel)
