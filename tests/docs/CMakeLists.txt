# README.md and docs/ name only paths that exist and keep to the code as it is (check_docs.sh).
add_test(NAME test_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(test_docs PROPERTIES LABELS unit)
