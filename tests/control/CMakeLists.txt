dcmstress_test(test_control_quintic SOURCES test_quintic.cpp LIBS dcmstress::control)
dcmstress_test(test_control_swing_trajectory SOURCES test_swing_trajectory.cpp LIBS dcmstress::control)
dcmstress_test(test_control_gait SOURCES test_gait.cpp LIBS dcmstress::control)
dcmstress_test(test_control_wrench_distribution SOURCES test_wrench_distribution.cpp LIBS dcmstress::control)
dcmstress_test(test_control_tick_allocation SOURCES test_tick_allocation.cpp
  LIBS dcmstress::control dcmstress::test_toro dcmstress::test_allocation_counter)
dcmstress_test(test_control_reference_pipeline SOURCES test_reference_pipeline.cpp LIBS dcmstress::control)
dcmstress_test(test_control_contact_schedule SOURCES test_contact_schedule.cpp LIBS dcmstress::control)
dcmstress_test(test_control_whole_body_controller SOURCES test_whole_body_controller.cpp
  LIBS dcmstress::control dcmstress::test_toro)
dcmstress_test(test_control_qp_whole_body_controller SOURCES test_qp_whole_body_controller.cpp
  LIBS dcmstress::control dcmstress::test_toro)
dcmstress_test(test_control_whole_body_kind SOURCES test_whole_body_kind.cpp LIBS dcmstress::control)
