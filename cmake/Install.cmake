# What `cmake --install` adds to the layers fbv_layer installs (cmake/Layers.cmake): the headers
# outside a layer's folder, the CMake package fbverify, the shipped models, the docs and the man
# page; and `cpack -G DEB`'s settings (docs/install.md).
include(CMakePackageConfigHelpers)

file(GLOB FBV_LOOSE_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/fbv/*.hpp)
install(FILES ${FBV_LOOSE_HEADERS} ${PROJECT_BINARY_DIR}/generated/fbv/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fbv)

set(FBV_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fbverify)
install(EXPORT fbverifyTargets NAMESPACE fbverify:: DESTINATION ${FBV_PACKAGE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fbverifyConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fbverifyConfig.cmake INSTALL_DESTINATION ${FBV_PACKAGE_DIR})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fbverifyConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fbverifyConfig.cmake ${PROJECT_BINARY_DIR}/fbverifyConfigVersion.cmake
        DESTINATION ${FBV_PACKAGE_DIR})

# The gains files name their model, and the models their URDF, relative to their own folder: the
# folders are copied whole.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DATADIR}/fbverify)

# The man page, from the built program's own help (cmake/man_page.cmake).
set(FBV_MAN_PAGE ${PROJECT_BINARY_DIR}/fbverify.1)
add_custom_command(OUTPUT ${FBV_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:fbverify> -DVERSION=${PROJECT_VERSION} -DOUTPUT=${FBV_MAN_PAGE}
          -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS fbverify ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
  COMMENT "Writing the man page fbverify.1 from fbverify --help")
add_custom_target(fbv_man_page ALL DEPENDS ${FBV_MAN_PAGE})
install(FILES ${FBV_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# `cpack -G DEB` in the build folder: a .deb of what is installed above, into /usr. Its Depends
# are the runtime packages of the shared libraries fbverify links, as dpkg-shlibdeps finds them
# (docs/install.md): no -dev package, which only building against the CMake package needs.
set(CPACK_PACKAGE_NAME fbverify)
set(CPACK_PACKAGE_CONTACT "fbverify maintainers <maintainers@users.noreply.fbverify.example>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
