# Tests of dcm; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
foreach(unit timing phase footstep_plan reference_generator footstep_sensitivity convex_polygon ankle_set
        step_limits step_adjuster stumble tracking tick_allocation lip_push_recovery)
  dcmstress_test(test_dcm_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::dcm LABELS unit)
endforeach()
