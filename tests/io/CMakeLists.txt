# Tests of lib/io: text formats and plots, with no physics engine.
foreach(unit csv_fields external_sort input_limits strict_toml_table text_file xml_escape svg_line_plot svg_heat_map svg_polar_plot)
  dcmstress_test(test_io_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::io LABELS unit)
endforeach()
