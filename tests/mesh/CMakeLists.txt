# Tests of lib/mesh.
dcmstress_test(test_mesh_file SOURCES test_mesh_file.cpp LIBS dcmstress::mesh dcmstress::test_toro LABELS unit)
dcmstress_test(test_mesh_geometry SOURCES test_mesh_geometry.cpp LIBS dcmstress::mesh LABELS unit)
