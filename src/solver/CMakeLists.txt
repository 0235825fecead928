sisph_module(solver SOURCES setup.cpp body_coupling.cpp load_update.cpp simulation_detail.cpp simulation_2d.cpp simulation_3d.cpp
    body_contact.cpp recorder.cpp summary.cpp stages/plan.cpp stages/predictor.cpp stages/pressure.cpp
    stages/corrector.cpp stages/body_stages.cpp stages/gap_fluid.cpp
  DEPENDS sisph::core sisph::scene sisph::domain sisph::boundary sisph::ppe sisph::sph sisph::io
          sisph::rigid sisph::contact
  PRIVATE_DEPENDS PkgConfig::PETSC nlohmann_json::nlohmann_json)
target_compile_definitions(sisph_solver PRIVATE SISPH_VERSION="${PROJECT_VERSION}")
# The git commit for provenance in summary.json, taken at every build (not at configure time,
# which left a rebuilt binary naming an older commit).
set(git_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(sisph_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${git_commit_cpp}
          -P ${CMAKE_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${git_commit_cpp}
  COMMENT "git commit for provenance")
target_sources(sisph_solver PRIVATE ${git_commit_cpp})
target_include_directories(sisph_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(sisph_solver sisph_git_commit)
