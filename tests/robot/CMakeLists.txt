# Tests of lib/robot.
dcmstress_test(test_robot_config SOURCES test_robot_config.cpp LIBS dcmstress::robot)
