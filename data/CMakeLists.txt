# What a desktop needs to know splinelab (desktop entry, shared MIME type, icon, man page) and the install
# rules for it all: `cmake --install build --prefix P`; `cpack -G DEB` in the build folder packages the same.
include(GNUInstallDirs)

find_program(RSVG_CONVERT rsvg-convert)
if(NOT RSVG_CONVERT)
  message(FATAL_ERROR "rsvg-convert (Debian package librsvg2-bin) not found: run scripts/setup-debian.sh")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The PNG sizes of the icon theme, drawn from the one SVG at build time.
set(SPLINELAB_ICON_SIZES 16 22 24 32 48 64 128 256)
set(icon_pngs)
foreach(size IN LISTS SPLINELAB_ICON_SIZES)
  set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/splinelab.png)
  add_custom_command(
    OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
    COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} -o ${png} ${CMAKE_CURRENT_SOURCE_DIR}/splinelab.svg
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/splinelab.svg
    COMMENT "Drawing the ${size}x${size} icon"
    VERBATIM)
  list(APPEND icon_pngs ${png})
  install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

# splinelab(1) from the built program's --help texts.
set(man_page ${CMAKE_CURRENT_BINARY_DIR}/splinelab.1)
add_custom_command(
  OUTPUT ${man_page}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/man_page.py $<TARGET_FILE:splinelab> ${man_page}
          ${PROJECT_VERSION}
  DEPENDS splinelab ${CMAKE_CURRENT_SOURCE_DIR}/man_page.py
  COMMENT "Writing the man page from splinelab --help"
  VERBATIM)

add_custom_target(splinelab_data ALL DEPENDS ${icon_pngs} ${man_page})

install(TARGETS splinelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES splinelab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES splinelab.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES splinelab.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The program embeds these (it reads nothing from here); installed for users to open, copy and learn from.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/splinelab)

# The Debian package: dependencies from dpkg-shlibdeps, plus the two libraries splinelab dlopens, which it
# cannot see. The desktop, MIME and icon caches are refreshed by those packages' dpkg triggers.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME splinelab)
set(CPACK_PACKAGE_VENDOR splinelab)
set(SPLINELAB_MAINTAINER "splinelab maintainers <maintainers@splinelab.invalid>" CACHE STRING
    "The .deb's Maintainer field")
set(CPACK_PACKAGE_CONTACT "${SPLINELAB_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "interactive editor for spline curves")
# The package's long description (dpkg puts the summary above it): Debian's lines of at most 80 columns.
set(CPACK_PACKAGE_DESCRIPTION
    "Draws interpolating and approximating spline curves (Bezier, Hermite,\n\
polynomial) live, exact to the number. Its export and render commands work\n\
headless: CSV, JSON, SVG, OBJ and PNG.")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# fonts-dejavu-core: the UI font (DejaVu Sans), loaded at run time from its path (src/platform/ui_context.hpp).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libglfw3, fonts-dejavu-core")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
include(CPack)
