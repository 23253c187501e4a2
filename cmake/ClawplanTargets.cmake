# Helpers that declare the project's libraries the same way everywhere.

# clawplan_core_library(<concept> SOURCES <.cc>... [DEPENDS <concept>...]
#                       [EXTERNAL <target>...])
#
# One concept of the geometry core as the static library clawplan_<concept>
# (alias clawplan::<concept>, exported as clawplan::<concept>). Its public
# headers live under core/include/clawplan/; its sources and internal
# headers under core/<concept>/, visible only to the core's own targets
# (and, through clawplan_core_internal, to the tests). DEPENDS names the
# other concepts it may use: the layering is the link graph, and
# tests/core/layering_test.py checks that no source includes a concept it
# does not declare.
function(clawplan_core_library concept)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;EXTERNAL" ${ARGN})
  set(target clawplan_${concept})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(clawplan::${concept} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/core)
  set(deps "")
  foreach(dep IN LISTS ARG_DEPENDS)
    list(APPEND deps clawplan_${dep})
  endforeach()
  target_link_libraries(${target} PUBLIC ${deps} ${ARG_EXTERNAL})
  # The geometry is the hot path of every request.
  target_compile_options(${target} PRIVATE -O3)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${concept})
  set_property(GLOBAL APPEND PROPERTY CLAWPLAN_EXPORTED_TARGETS ${target})
  string(REPLACE ";" "," dep_text "${ARG_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY CLAWPLAN_CORE_LAYERS "${concept}:${dep_text}")
endfunction()

# clawplan_exported_library(<target>): marks a library outside the core
# (clawplan_proto, clawplan_api, clawplan_client) for install(EXPORT).
function(clawplan_exported_library target export_name)
  add_library(clawplan::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  set_property(GLOBAL APPEND PROPERTY CLAWPLAN_EXPORTED_TARGETS ${target})
endfunction()
