mrta_add_test(test_app SOURCES cli_test.cpp LIBS mrta_core)
