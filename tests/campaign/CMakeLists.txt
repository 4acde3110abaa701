# Tests of campaign; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
dcmstress_test(test_campaign_robot_config SOURCES test_robot_config.cpp LIBS dcmstress::campaign)
