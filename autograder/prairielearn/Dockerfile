# PrairieLearn's external grader for @ASSIGNMENT@, written by `grade package --prairielearn @ASSIGNMENT@`.
# In the unzipped folder:  docker build -t COURSE/dynlab-@ASSIGNMENT@ .  then push the image and
# name it in the question's info.json (see info.json beside this file).
# Debian 12 has the CMake CMakeLists.txt asks for (3.25) and every package setup.sh installs.
FROM debian:12
# The grader's sources with setup.sh and run.sh: setup.sh (the Gradescope package's own) installs
# the packages, builds the grader, precomputes the known mistakes' outputs and closes the hidden
# cases and the model answer to everyone but root. Submissions run as nobody.
COPY . /autograder/source
RUN bash /autograder/source/setup.sh && rm -rf /var/lib/apt/lists/*
# PrairieLearn mounts /grade (the submission in /grade/student) and runs the entry point named in
# info.json: /autograder/source/run.sh.
CMD ["/autograder/source/run.sh"]
