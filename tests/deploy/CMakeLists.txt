# Dockerfile, deploy/docker-compose.yml and deploy/k8s/*.yaml agree with each
# other and with grasp_server's flags (python3-yaml; no Docker or cluster).
add_test(NAME deploy_manifests COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/deploy_manifests_test.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(deploy_manifests PROPERTIES TIMEOUT 600)
