# Tests of lib/robot.
dcmstress_test(test_robot_config SOURCES test_robot_config.cpp LIBS dcmstress::robot)
dcmstress_test(test_robot_info SOURCES test_robot_info.cpp LIBS dcmstress::robot dcmstress::test_cli LABELS unit)
