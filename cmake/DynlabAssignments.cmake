# The assignments: one per lesson folder, the same name under exercises/, solutions/ and
# autograder/. The stem (underscores) names the files: exercises/newton-euler/newton_euler.hpp.
set(DYNLAB_ASSIGNMENTS rigid-body-acceleration inertia-tensors newton-euler equations-of-motion lagrange statics
    toolbox-dynamics trajectory-torques)

# The assignments whose model answer is in this tree: all of them in the repository, only the
# packaged one in a Gradescope or PrairieLearn package (which ships no other assignment's answer).
set(DYNLAB_SOLVED_ASSIGNMENTS "")
foreach(name ${DYNLAB_ASSIGNMENTS})
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/../solutions/${name})
    list(APPEND DYNLAB_SOLVED_ASSIGNMENTS ${name})
  endif()
endforeach()

function(dynlab_assignment_stem name out)
  string(REPLACE "-" "_" stem "${name}")
  set(${out} ${stem} PARENT_SCOPE)
endfunction()
