# The course kit's instructor side: what checks the assignment's grading and never goes into a
# student's kit (tools/make-student-kit leaves this folder out; tests/CMakeLists.txt adds it only
# where it exists). The project's own erl2d carries the solution (src/evo/plugins/
# tournament_selection.cpp); the two test-only executables below are the same CLI with another
# make_tournament_selection as an object of the executable, so the linker never takes the
# solution out of erl2d_evo's archive.

# The student's placeholder, exactly as the kit carries it.
add_executable(erl2d_course_stub ${PROJECT_SOURCE_DIR}/docs/course/student-kit/src/evo/plugins/tournament_selection.cpp)
target_link_libraries(erl2d_course_stub PRIVATE erl2d_cli_main erl2d_cli_objects)
target_include_directories(erl2d_course_stub PRIVATE ${PROJECT_SOURCE_DIR}/src)
erl2d_deterministic(erl2d_course_stub)
# tools/grade with the stub fails with a first-divergence message; with the solution (erl2d
# itself) it passes (a 3-generation prefix of the golden each, a few seconds).
add_test(NAME course_grade_stub_fails_solution_passes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grade_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:erl2d_course_stub> $<TARGET_FILE:erl2d> ${CMAKE_CURRENT_BINARY_DIR}/grade)
# whole-run: two course trials (the sanitizer pass leaves it to the Release one; the grader's
# parts are under the sanitizers in tests/course/test_handout.cpp and tests/cli/test_course.cpp).
set_tests_properties(course_grade_stub_fails_solution_passes PROPERTIES LABELS "course;whole-run")

# Rule-level grading (docs/course/rules/tournament.csv): the solution scores full marks on the
# rules, and each deliberately wrong tournament (wrong_tournaments.cpp, picked by
# ERL2D_WRONG_TOURNAMENT) loses the points of the rule it breaks (no run: a second or two).
add_executable(erl2d_course_wrong wrong_tournaments.cpp)
target_link_libraries(erl2d_course_wrong PRIVATE erl2d_cli_main erl2d_cli_objects)
erl2d_deterministic(erl2d_course_wrong)
add_test(NAME course_rules_wrong_versions_lose_points
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rules_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:erl2d> $<TARGET_FILE:erl2d_course_wrong> ${CMAKE_CURRENT_BINARY_DIR}/rules)
set_tests_properties(course_rules_wrong_versions_lose_points PROPERTIES LABELS course)

# The course pictures in headless Chromium (tools/screenshot); skipped where chromium is absent.
add_test(NAME course_pictures_in_chromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:erl2d>
                 ${CMAKE_CURRENT_BINARY_DIR}/pictures)
set_tests_properties(course_pictures_in_chromium PROPERTIES LABELS "course;chromium" SKIP_RETURN_CODE 3)

# The Python track (docs/course/python.md): tools/grade --python grades the Python stub below full
# marks and reference_tournament.py at full marks (3-generation prefix), and each deliberately
# wrong Python version (wrong_tournament.py) loses its rule's points.
if(TARGET erl2d_python)
  add_test(NAME course_python_grade_stub_fails_reference_passes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_grade_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/python_grade)
  set_tests_properties(course_python_grade_stub_fails_reference_passes PROPERTIES LABELS "course;python")
endif()

# tools/make-student-kit: the kit holds no solution, carries the stub in the solution's place,
# and its own tests/CMakeLists.txt configures without this folder (a configure, no build: the
# kit's build and test suite are the documented `student-kit` check, docs/course/instructor/README.md).
add_test(NAME course_student_kit_has_no_solution
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/student_kit_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kit)
set_tests_properties(course_student_kit_has_no_solution PROPERTIES LABELS course SKIP_RETURN_CODE 3)

# The kit used as a student would: its tools/run-tests with the placeholder and with a correct
# solution, then its tools/grade at full marks (about 20 minutes: ctest -L student-kit; tools/run-tests
# leaves it out of its default run).
add_test(NAME course_student_kit_builds_and_passes_its_tests
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kit_full_check.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kit-full)
set_tests_properties(course_student_kit_builds_and_passes_its_tests PROPERTIES LABELS student-kit TIMEOUT 3600 SKIP_RETURN_CODE 3)
