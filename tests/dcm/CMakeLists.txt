# Tests of dcm; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
foreach(unit timing phase footstep_plan reference_generator convex_polygon ankle_set
        step_limits step_adjuster stumble tracking dcm_integrator lip_push_recovery)
  dcmstress_test(test_dcm_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::dcm LABELS unit)
endforeach()
dcmstress_test(test_dcm_footstep_sensitivity SOURCES test_footstep_sensitivity.cpp
  LIBS dcmstress::dcm dcmstress::test_support LABELS unit)
dcmstress_test(test_dcm_tick_allocation SOURCES test_tick_allocation.cpp
  LIBS dcmstress::dcm dcmstress::test_allocation_counter LABELS unit)
