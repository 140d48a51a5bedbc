# The assignments: one per lesson folder, the same name under exercises/, solutions/ and
# autograder/. The stem (underscores) names the files: exercises/newton-euler/newton_euler.hpp.
set(DYNLAB_ASSIGNMENTS rigid-body-acceleration inertia-tensors newton-euler equations-of-motion lagrange statics
    toolbox-dynamics)

function(dynlab_assignment_stem name out)
  string(REPLACE "-" "_" stem "${name}")
  set(${out} ${stem} PARENT_SCOPE)
endfunction()
