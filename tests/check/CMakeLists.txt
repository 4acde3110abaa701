# Tests of lib/check: they link no physics engine, like the library.
dcmstress_test(test_check SOURCES test_check.cpp LIBS dcmstress::check)
