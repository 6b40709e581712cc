add_executable(mrtasim
  main.cpp
)
target_link_libraries(mrtasim PRIVATE mrta_engine mrta_allocation mrta_planning mrta_physics mrta_io mrta_render CLI11::CLI11 Threads::Threads)
mrta_module_options(mrtasim)
