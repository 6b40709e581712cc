mrta_add_test(test_maps SOURCES maps_test.cpp LIBS mrta_io)
