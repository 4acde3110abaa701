# lib/io: the text formats and plots of the upper layers, with no robotics:
# input limits (size, lines, TOML and XML nesting), strict TOML tables, CSV
# fields and round-trip decimals, whole files written atomically, files read
# and written line by line, an external sort of lines, the lock of
# an output folder, SVG plots, XML escaping. May use lib/common, toml++ and Eigen.
add_library(dcmstress_io STATIC
  src/csv_fields.cpp
  src/external_sort.cpp
  src/file_writer.cpp
  src/input_limits.cpp
  src/line_reader.cpp
  src/output_lock.cpp
  src/strict_toml_table.cpp
  src/svg_heat_map.cpp
  src/svg_line_plot.cpp
  src/svg_polar_plot.cpp
  src/text_file.cpp
  src/toml_nesting.cpp
  src/xml_escape.cpp
  src/xml_outline.cpp
)
add_library(dcmstress::io ALIAS dcmstress_io)
target_include_directories(dcmstress_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_io PUBLIC dcmstress::common Eigen3::Eigen tomlplusplus::tomlplusplus)
