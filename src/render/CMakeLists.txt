# Render: off-screen figures (OSMesa, legacy GL), FreeType text, libpng output. Reads result files only.
add_library(subgrade_render STATIC
  image.cpp
  colormap.cpp
  gl_context.cpp
  text.cpp
  canvas.cpp
  result_files.cpp
  figure_parts.cpp
  figure_soft_contact.cpp
  figure_rotational_soft_contact.cpp
  figure_section.cpp
  figure_load_settlement.cpp
  figure_cycles.cpp
  figure_cycles_data.cpp
  figure_overview.cpp
  figure_ensemble_data.cpp
  figure_ensemble.cpp
  figure_sweep.cpp
  figure_fit.cpp
  figures.cpp
)
target_link_libraries(subgrade_render
  PUBLIC subgrade_core
  PRIVATE subgrade_io  # the shared CSV reader
  PRIVATE PkgConfig::OSMESA Freetype::Freetype PNG::PNG nlohmann_json::nlohmann_json)
subgrade_warnings(subgrade_render)
