# tests of src/render (headless: OSMesa, FreeType, libpng)
subgrade_test(render_test
  SOURCES image_test.cpp colormap_test.cpp canvas_test.cpp figures_test.cpp figure_sweep_test.cpp figure_cycles_test.cpp
  LIBS subgrade_render)
