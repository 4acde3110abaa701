dcmstress_test(test_control_quintic SOURCES test_quintic.cpp LIBS dcmstress::control)
dcmstress_test(test_control_swing_trajectory SOURCES test_swing_trajectory.cpp LIBS dcmstress::control)
dcmstress_test(test_control_gait SOURCES test_gait.cpp LIBS dcmstress::control)
dcmstress_test(test_control_wrench_distribution SOURCES test_wrench_distribution.cpp LIBS dcmstress::control)
