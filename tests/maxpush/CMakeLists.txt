# Tests of lib/maxpush.
foreach(unit max_push_search max_push_toml)
  dcmstress_test(test_maxpush_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::maxpush)
endforeach()
dcmstress_cli_test(test_maxpush_cli SOURCES test_cli_max_push.cpp)
