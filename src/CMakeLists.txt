# Modules in dependency order: core <- scene (the Scene and its plain parameter types);
# core <- neighbours <- sph <- boundary <- ppe, with sph, boundary and ppe also on scene;
# core, scene <- domain; core <- io; core <- rigid <- contact (which also uses boundary); solver on
# top of all of them; config on scene alone (not on solver). Each module links only what it may use.
foreach(module core scene neighbours sph boundary ppe domain io rigid contact solver config)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
