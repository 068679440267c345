pdp_test(test_run_format SOURCES test_run_format.cpp LIBS pdp_run_format)
