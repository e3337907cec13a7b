# The installable CMake package: `cmake --install build --prefix DIR` puts the libraries and
# headers, the trajkit program and lib/cmake/trajkit/trajkitConfig.cmake (+ version file) into
# DIR; a consumer writes find_package(trajkit REQUIRED) and links trajkit::dynamics etc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Helper targets of this build that installed libraries link (non-imported, so they travel in
# the export set; their contents are absolute system paths).
foreach(helper IN ITEMS trajkit_urdfdom trajkit_ompl)
  if(TARGET ${helper})
    install(TARGETS ${helper} EXPORT trajkitTargets)
  endif()
endforeach()

set(TRAJKIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/trajkit)
install(EXPORT trajkitTargets NAMESPACE trajkit:: DESTINATION ${TRAJKIT_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/trajkitConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/trajkitConfig.cmake INSTALL_DESTINATION ${TRAJKIT_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/trajkitConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/trajkitConfig.cmake ${PROJECT_BINARY_DIR}/trajkitConfigVersion.cmake
        DESTINATION ${TRAJKIT_CMAKE_DIR})
if(TRAJKIT_EXPORTS_MAP)  # see TrajkitExports.cmake and README, "Using trajkit from CMake"
  install(FILES ${TRAJKIT_EXPORTS_MAP} DESTINATION ${TRAJKIT_CMAKE_DIR} RENAME executable_exports.map)
  install(FILES ${TRAJKIT_EXPORTS_LIST} DESTINATION ${TRAJKIT_CMAKE_DIR} RENAME executable_exports.list)
endif()
