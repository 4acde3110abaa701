# Tests of sim; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
