# SPDX-License-Identifier: MIT
# Grading a lighting model in one process (docs/exercises.md): the probe scenes, the
# catalogue of mistakes, the diagnosis, the verdict and the exercises' starters. Below the
# command line (app/, `shadelab grade` and `shadelab exercise`) and the page (web/), which
# both grade through it.
add_library(shadelab_grade STATIC
    GradeCandidate.cpp GradeDiagnosis.cpp GradeFile.cpp GradeMistakes.cpp GradeProbes.cpp
    GradeResult.cpp ExerciseText.cpp)
target_include_directories(shadelab_grade PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_grade
    PUBLIC shadelab_render shadelab_reference shadelab_scene shadelab_lighting shadelab_io
    PRIVATE nlohmann_json::nlohmann_json shadelab_warnings)
