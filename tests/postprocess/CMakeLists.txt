# The scripts of postprocess/ on the outputs of short runs, and their errors for a missing column
# or file (check_plots.sh). The venv of scripts/setup.sh when there is one; skipped without numpy
# and matplotlib.
if(TARGET sisph AND TARGET sisph_bench)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  if(EXISTS ${CMAKE_SOURCE_DIR}/.venv/bin/python)
    set(postprocess_python ${CMAKE_SOURCE_DIR}/.venv/bin/python)
  else()
    set(postprocess_python ${Python3_EXECUTABLE})
  endif()
  add_test(NAME test_postprocess
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_plots.sh $<TARGET_FILE:sisph>
                   $<TARGET_FILE:sisph_bench> ${postprocess_python} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/test_postprocess)
  set_tests_properties(test_postprocess PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# postprocess/render.py under pvpython (check_render.sh); skipped, with the reason, without
# pvpython (scripts/setup.sh --with-paraview) or a display (xvfb-run).
if(TARGET sisph)
  add_test(NAME test_render
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_render.sh $<TARGET_FILE:sisph>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_render)
  set_tests_properties(test_render PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
