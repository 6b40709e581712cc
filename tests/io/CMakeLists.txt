mrta_add_test(test_io
  SOURCES map_loader_test.cpp movingai_map_test.cpp scenario_loader_test.cpp scenario_errors_test.cpp atomic_file_test.cpp
          text_format_test.cpp png_codec_test.cpp largest_allocation.cpp round_reader_test.cpp cats_reader_test.cpp
          json_document_test.cpp
  LIBS mrta_io yaml-cpp)
