# Modules in dependency order: core <- neighbours <- sph <- boundary <- ppe; core <- domain; io;
# core <- rigid <- contact (which also uses boundary); solver on top; config last. Each module links
# only what it may use.
foreach(module core neighbours sph boundary ppe domain io rigid contact solver config)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
