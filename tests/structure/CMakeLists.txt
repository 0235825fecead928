# The structure the project keeps: file and function sizes in src/, and the module graph
# (check_structure.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME test_structure COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_structure.py
                                     ${CMAKE_SOURCE_DIR})
set_tests_properties(test_structure PROPERTIES LABELS unit)
