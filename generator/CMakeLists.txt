# The host-side generator: parse -> IR -> emit. Links GiNaC, yaml-cpp, kainjow mustache.
add_subdirectory(symbolic)

file(GLOB MPCGEN_TEMPLATE_FILES RELATIVE ${PROJECT_SOURCE_DIR}/templates
     CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.mustache ${PROJECT_SOURCE_DIR}/templates/stagewise/*.mustache
     ${PROJECT_SOURCE_DIR}/templates/qp/*.inc)
list(SORT MPCGEN_TEMPLATE_FILES)
set(MPCGEN_TEMPLATE_PATHS "")
foreach(name IN LISTS MPCGEN_TEMPLATE_FILES)
  list(APPEND MPCGEN_TEMPLATE_PATHS ${PROJECT_SOURCE_DIR}/templates/${name})
endforeach()
set(EMBEDDED_TEMPLATES ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
string(REPLACE ";" "|" MPCGEN_TEMPLATE_LIST "${MPCGEN_TEMPLATE_FILES}")
add_custom_command(
  OUTPUT ${EMBEDDED_TEMPLATES}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${EMBEDDED_TEMPLATES} -DTEMPLATE_DIR=${PROJECT_SOURCE_DIR}/templates
          -DFILES=${MPCGEN_TEMPLATE_LIST} -P ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
  DEPENDS ${MPCGEN_TEMPLATE_PATHS} ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
  COMMENT "Embedding templates/ into the generator"
  VERBATIM)

add_library(mpcgen_core STATIC
  description/description_reader.cpp
  description/smallest_eigenvalue.cpp
  description/yaml_access.cpp
  ir/discretization.cpp
  ir/lowering.cpp
  emit/ir_json.cpp
  emit/kernel_emitter.cpp
  emit/general_rows_emitter.cpp
  emit/maths_comment.cpp
  emit/number_format.cpp
  emit/output_sink.cpp
  emit/runtime_data.cpp
  emit/solver_emitter.cpp
  emit/storage.cpp
  emit/template_renderer.cpp
  generate.cpp
  ${EMBEDDED_TEMPLATES})
target_include_directories(mpcgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpcgen_core PUBLIC mpcgen_symbolic yaml-cpp nlohmann_json::nlohmann_json)
target_compile_options(mpcgen_core PRIVATE -Wall -Wextra)

add_executable(mpcgen main.cpp)
target_link_libraries(mpcgen PRIVATE mpcgen_core CLI11::CLI11)
target_compile_options(mpcgen PRIVATE -Wall -Wextra)

# Prints a description's `name:` (yaml-cpp only); mpcgen_add_solver() runs it at configure time.
add_executable(mpcgen-solver-name solver_name/mpcgen_solver_name.cpp)
target_link_libraries(mpcgen-solver-name PRIVATE yaml-cpp)
target_compile_options(mpcgen-solver-name PRIVATE -Wall -Wextra)
