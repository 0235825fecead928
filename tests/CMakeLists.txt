# One folder of tests per module; each folder registers its tests with sisph_test().
# The sanitizer build runs only the unit and MPI tiers (scripts/test.sh), so it does not build the
# validation executables. docs and structure have no library: their tests are scripts over the tree;
# postprocess runs the Python scripts on the application's outputs (not in the sanitizer build).
foreach(dir core neighbours sph boundary ppe domain io rigid contact solver config validation docs
        structure postprocess)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND TARGET sisph_${dir} OR
     (dir STREQUAL "validation" AND NOT SISPH_SANITIZE AND TARGET sisph_config AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt) OR
     (dir STREQUAL "postprocess" AND NOT SISPH_SANITIZE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt) OR
     ((dir STREQUAL "docs" OR dir STREQUAL "structure") AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt))
    add_subdirectory(${dir})
  endif()
endforeach()
