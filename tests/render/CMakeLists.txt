# tests of src/render (headless: OSMesa, FreeType, libpng)
subgrade_test(render_test
  SOURCES image_test.cpp colormap_test.cpp canvas_test.cpp figures_test.cpp figure_sweep_test.cpp figure_cycles_test.cpp
  LIBS subgrade_render)
# The rotational soft contact's figure.
subgrade_test(figure_rotational_soft_contact_test
  SOURCES figure_rotational_soft_contact_test.cpp
  LIBS subgrade_render)
