# Install rules and CPack: a Debian package with the desktop entry, icon and AppStream metadata,
# and (option EXO_INSTALL_DATA) the public gait data so the installed program finds its default
# population in <prefix>/share/exosuit-workbench/data (the data search order's second place).
option(EXO_INSTALL_DATA "Install the shared gait data (WBDS population etc.) with the program" ON)

install(FILES ${PROJECT_SOURCE_DIR}/packaging/exosuit-workbench.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/io.github.exosuit_workbench.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/exosuit-workbench.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
if(EXO_INSTALL_DATA AND IS_DIRECTORY "${EXO_SHARED_DATA_DIR}")
  install(DIRECTORY "${EXO_SHARED_DATA_DIR}/"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/exosuit-workbench/data
          PATTERN "*.c3d" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
endif()

set(CPACK_PACKAGE_NAME "exosuit-workbench")
set(CPACK_PACKAGE_VENDOR "Exosuit Workbench developers")
set(CPACK_PACKAGE_CONTACT "Exosuit Workbench developers <exosuit-workbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
