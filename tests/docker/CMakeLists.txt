# tests/docker: the docker/ set-up built and run with Podman and
# docker-compose (label docker). Needs root and the Debian mirror; builds the
# whole project inside an image, so it takes many minutes. Only with
# -DMPCG_DOCKER_TESTS=ON.
add_test(NAME docker_compose_mixed
         COMMAND ${PROJECT_SOURCE_DIR}/tests/docker/run-compose-test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docker_compose_mixed PROPERTIES LABELS docker TIMEOUT 3600 RUN_SERIAL TRUE)
