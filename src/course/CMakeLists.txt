# course: the course's grading (docs/course/): the rule-level grading of a tournament selection
# on synthetic populations (rules.h, its cases and handout read through runfolder), the course
# golden of one trial and its comparison (golden.h, in the golden module's format), and the
# score of both parts with its report (grade.h), for `erl2d grade` and Python's erl2d.grade.
# Depends on golden and what it uses; only cli and python use it.
add_library(erl2d_course STATIC rules.cpp golden.cpp grade.cpp)
target_link_libraries(erl2d_course PUBLIC erl2d_golden erl2d_runfolder erl2d_evo erl2d_core)
erl2d_deterministic(erl2d_course)
