# server/: the geometry core (core/), the wire-format codecs (api/) and the
# gRPC service (service/, grasp_server).
add_subdirectory(api)
add_subdirectory(service)
