# Tests of model; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
dcmstress_test(test_model_urdf_loader SOURCES test_urdf_loader.cpp LIBS dcmstress::model)
dcmstress_test(test_model_kinematics SOURCES test_kinematics.cpp LIBS dcmstress::model)
dcmstress_test(test_model_center_of_mass SOURCES test_center_of_mass.cpp LIBS dcmstress::model)
dcmstress_test(test_model_dynamics SOURCES test_dynamics.cpp LIBS dcmstress::model)
dcmstress_test(test_model_stance SOURCES test_stance.cpp LIBS dcmstress::model)
