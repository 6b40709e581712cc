mrta_add_test(test_maps COST 60 SOURCES maps_test.cpp LIBS mrta_io)
