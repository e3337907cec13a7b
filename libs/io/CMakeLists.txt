# io is two libraries: io_model (YAML reading with locations, robot files and the compiled-in
# catalogue), which the other modules' tests link without pulling in every module, and io
# (problem files, result writers, plots), which uses all modules.

# The catalogue: every data/robots/*.yaml compiled in as a string.
file(GLOB robot_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/robots/*.yaml)
list(SORT robot_files)
set(catalogue_entries "")
foreach(f IN LISTS robot_files)
  get_filename_component(stem ${f} NAME_WE)
  file(READ ${f} text)
  string(APPEND catalogue_entries "      {\"${stem}\", R\"trajkit_yaml(${text})trajkit_yaml\"},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/model/catalogue_data.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/catalogue_data.cpp @ONLY)

add_library(trajkit_io_model STATIC
  src/model/yaml_value.cpp src/model/robot_file.cpp src/model/geometry_file.cpp ${CMAKE_CURRENT_BINARY_DIR}/catalogue_data.cpp
  src/urdf/urdf_import.cpp src/urdf/urdf_geometry.cpp src/urdf/urdf_export.cpp)
add_library(trajkit::io_model ALIAS trajkit_io_model)
target_include_directories(trajkit_io_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> PRIVATE src/model)
target_link_libraries(trajkit_io_model PUBLIC trajkit::model yaml-cpp PRIVATE trajkit_urdfdom assimp::assimp)
target_compile_options(trajkit_io_model PRIVATE -Wall -Wextra)
trajkit_install_library(trajkit_io_model io_model ${CMAKE_CURRENT_SOURCE_DIR}/include)

file(GLOB io_sources CONFIGURE_DEPENDS src/*.cpp src/kinds/*.cpp)
add_library(trajkit_io STATIC ${io_sources})
add_library(trajkit::io ALIAS trajkit_io)
target_include_directories(trajkit_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> PRIVATE src)
set(io_deps trajkit::io_model nlohmann_json::nlohmann_json)
foreach(module IN ITEMS kinematics dynamics planning control sim optimize collision identify underactuated)
  if(TARGET trajkit_${module})
    list(APPEND io_deps trajkit::${module})
  endif()
endforeach()
target_link_libraries(trajkit_io PUBLIC ${io_deps})
target_compile_options(trajkit_io PRIVATE -Wall -Wextra)
trajkit_install_library(trajkit_io io)  # (headers installed with io_model: one include directory)
