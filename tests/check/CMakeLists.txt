# Tests of lib/check: they link no physics engine, like the library.
dcmstress_test(test_check SOURCES test_check.cpp LIBS dcmstress::check)
dcmstress_test(test_check_outcome SOURCES test_check_outcome.cpp LIBS dcmstress::check LABELS unit)
dcmstress_test(test_check_command SOURCES test_check_command.cpp LIBS dcmstress::check dcmstress::io LABELS unit)
dcmstress_test(test_check_strict_baseline SOURCES test_strict_baseline.cpp LIBS dcmstress::check LABELS unit)
