# Smoke tests of the examples (examples/*): each example's input, shortened,
# with the physics a short run can assert (tests/examples/test_examples.py).
# Included from tests/examples/CMakeLists.txt.
foreach(example monolayer showcase inner-wall-material granular-workflow)
  string(REPLACE "-" "_" name "${example}")
  add_test(NAME example_${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_examples.py ${example}
            ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/example-${example})
  set_tests_properties(example_${name} PROPERTIES TIMEOUT 900 LABELS examples)
endforeach()

# examples/friction (tests/examples/test_friction.py): its run.sh --quick.
add_test(NAME example_friction
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_friction.py ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/example-friction)
set_tests_properties(example_friction PROPERTIES TIMEOUT 900 LABELS examples)
