# Tests of the geometry core, one folder a concept (core/<concept>).
add_subdirectory(base)
add_subdirectory(compute)
add_subdirectory(geometry)
add_subdirectory(patch)
add_subdirectory(discriminator)
add_subdirectory(io)
add_subdirectory(frame)
add_subdirectory(resample)
add_subdirectory(profile)
add_subdirectory(roughness)
add_subdirectory(synth)
add_subdirectory(tiling)
add_subdirectory(multiscale)
add_subdirectory(claw)

# The layering: no core source includes gRPC, protobuf, spdlog or a concept
# its library does not declare (core/CMakeLists.txt), and no internal header
# is reachable from core/include.
add_test(NAME core_layering
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py
                 ${PROJECT_SOURCE_DIR}/core ${PROJECT_BINARY_DIR}/core_layers.txt)
