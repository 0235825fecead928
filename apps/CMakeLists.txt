if(TARGET sisph_config)
  add_executable(sisph sisph.cpp)
  target_link_libraries(sisph PRIVATE sisph::config sisph::solver sisph_warnings)
  # The benchmark (docs/performance.md): the same Simulation, timed over a fixed number of steps.
  add_executable(sisph_bench sisph_bench.cpp)
  target_link_libraries(sisph_bench PRIVATE sisph::config sisph::solver sisph_warnings)
endif()
