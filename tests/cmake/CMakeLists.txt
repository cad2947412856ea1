# worldc as an outside project uses it (check_consumer.py): add_subdirectory, include(worldc.cmake)
# alone, and find_package after cmake --install, each from an empty build folder; and the rules of
# regeneration. It builds the runtime three times (about 35 s on 2 cores): COST starts it first, and
# the label lets tests/run.sh --quick leave it out.
add_test(NAME cmake.consumer_project
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.py ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/consumer-work)
set_tests_properties(cmake.consumer_project PROPERTIES TIMEOUT 600 COST 1000 LABELS fresh-build)
