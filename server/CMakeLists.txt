# server/: the geometry core (core/, added by the top level) and the
# wire-format codecs (api/).
add_subdirectory(api)
