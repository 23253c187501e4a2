# grasp_server tests: unit tests of the service's pieces, the real binary end
# to end through the generated C++ stub, and a Python client built from
# proto/ unchanged. Every server listens on 127.0.0.1 only.
find_package(gRPC CONFIG REQUIRED)

clawplan_add_test(service_unit_test
  admission_control_test.cc
  log_line_test.cc
  patch_assembler_test.cc
  prometheus_text.cc
  server_config_test.cc
  service_metrics_test.cc
)
target_link_libraries(service_unit_test PRIVATE clawplan_service nlohmann_json::nlohmann_json)

clawplan_add_test(grasp_service_test
  grasp_service_test.cc
  grpc_channels.cc
  health_reflection_calls.cc
  local_answer.cc
  process_cpu_time.cc
)
target_link_libraries(grasp_service_test PRIVATE clawplan_api clawplan_test_support
                      clawplan_test_wall_requests gRPC::grpc++ nlohmann_json::nlohmann_json)
target_compile_definitions(grasp_service_test PRIVATE
  CLAWPLAN_GRASP_SERVER="$<TARGET_FILE:grasp_server>"
  CLAWPLAN_EXPECTED_VERSION="${PROJECT_VERSION}")
add_dependencies(grasp_service_test grasp_server)

# The Python client needs Debian's python3-grpcio and python3-protobuf, and
# python3-grpc-tools or (as on Debian 12, whose grpc_tools is too old for
# proto3 `optional`) protoc + grpc_python_plugin. Prefer the system
# interpreter: a pyenv or venv python3 first on PATH may lack them.
set(CLAWPLAN_SERVICE_PYTHON "")
foreach(candidate /usr/bin/python3 python3)
  execute_process(COMMAND ${candidate} -c "import grpc, google.protobuf"
                  RESULT_VARIABLE import_failed OUTPUT_QUIET ERROR_QUIET)
  if(import_failed EQUAL 0)
    set(CLAWPLAN_SERVICE_PYTHON ${candidate})
    break()
  endif()
endforeach()
if(CLAWPLAN_SERVICE_PYTHON)
  add_test(NAME python_client
           COMMAND ${CLAWPLAN_SERVICE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
                   --server $<TARGET_FILE:grasp_server>
                   --proto-dir ${PROJECT_SOURCE_DIR}/proto)
else()
  message(WARNING "python_client test: no python3 can import grpc and google.protobuf "
                  "(apt-get install python3-grpcio python3-protobuf); it will fail")
  add_test(NAME python_client
           COMMAND sh -c "echo 'python_client: no python3 with grpc and google.protobuf (install python3-grpcio python3-protobuf)' >&2; exit 1")
endif()
set_tests_properties(python_client PROPERTIES TIMEOUT 120)

# --metrics-listen end to end: the real binary scraped over HTTP, its
# counters against the calls made.
clawplan_add_test(metrics_endpoint_test
  metrics_endpoint_test.cc
  grpc_channels.cc
  http_get.cc
  prometheus_text.cc
)
target_link_libraries(metrics_endpoint_test PRIVATE clawplan_api clawplan_test_support
                      clawplan_test_wall_requests gRPC::grpc++)
target_compile_definitions(metrics_endpoint_test PRIVATE
  CLAWPLAN_GRASP_SERVER="$<TARGET_FILE:grasp_server>"
  CLAWPLAN_EXPECTED_VERSION="${PROJECT_VERSION}")
add_dependencies(metrics_endpoint_test grasp_server)

# The same /metrics read by Prometheus's own text parser (Debian's
# python3-prometheus-client), with a Python gRPC client making the calls.
set(CLAWPLAN_METRICS_PYTHON "")
if(CLAWPLAN_SERVICE_PYTHON)
  execute_process(COMMAND ${CLAWPLAN_SERVICE_PYTHON} -c "import prometheus_client.parser"
                  RESULT_VARIABLE import_failed OUTPUT_QUIET ERROR_QUIET)
  if(import_failed EQUAL 0)
    set(CLAWPLAN_METRICS_PYTHON ${CLAWPLAN_SERVICE_PYTHON})
  endif()
endif()
if(CLAWPLAN_METRICS_PYTHON)
  add_test(NAME python_metrics
           COMMAND ${CLAWPLAN_METRICS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/metrics_python_test.py
                   --server $<TARGET_FILE:grasp_server>
                   --proto-dir ${PROJECT_SOURCE_DIR}/proto)
else()
  message(WARNING "python_metrics test: no python3 can import grpc and prometheus_client "
                  "(apt-get install python3-grpcio python3-prometheus-client); it will fail")
  add_test(NAME python_metrics
           COMMAND sh -c "echo 'python_metrics: no python3 with grpc and prometheus_client (install python3-grpcio python3-prometheus-client)' >&2; exit 1")
endif()
set_tests_properties(python_metrics PROPERTIES TIMEOUT 120)

# PlanGrasp and the plan option of Analyze / StreamAnalyze against the real
# binary, compared with the pose planner in-process on tests/claw's walls.
clawplan_add_test(plan_grasp_test plan_grasp_test.cc grpc_channels.cc)
target_link_libraries(plan_grasp_test PRIVATE clawplan_api clawplan_test_support gRPC::grpc++)
target_compile_definitions(plan_grasp_test PRIVATE
  CLAWPLAN_GRASP_SERVER="$<TARGET_FILE:grasp_server>")
add_dependencies(plan_grasp_test grasp_server)

clawplan_add_test(tile_request_test
  tile_request_test.cc
  grpc_channels.cc
  local_answer.cc
)
target_link_libraries(tile_request_test PRIVATE clawplan_api clawplan_test_support
                      clawplan_test_wall_requests clawplan_oracle_cases gRPC::grpc++)
target_compile_definitions(tile_request_test PRIVATE
  CLAWPLAN_GRASP_SERVER="$<TARGET_FILE:grasp_server>")
add_dependencies(tile_request_test grasp_server)
