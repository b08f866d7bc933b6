# `cmake --install` (README "Install"): the binary, its man page, the documentation and the
# farm templates, in the GNU layout under CMAKE_INSTALL_PREFIX (/usr/local by default):
#   bin/ryanrender
#   lib/ryanrender/libryan_oiio.so (OpenImageIO and OpenColorIO, loaded on first use)
#   share/man/man1/ryanrender.1
#   share/doc/ryanrender/{README.md,LICENSE,docs/*.md}
#   share/ryanrender/farm/{ryanrender.openjd.yaml,ryanrender.slurm.sh}
include(GNUInstallDirs)

install(TARGETS ryanrender RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Where src/io/oiio_module.cpp looks for it first: RYAN_OIIO_MODULE_INSTALLED, relative to bin/.
install(TARGETS ryan_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ryanrender)

# The man page is generated from `ryanrender --help` and `--version` by help2man (Debian's
# help2man, which tools/install-deps.sh installs), so it cannot drift from the options; the
# sections --help has no room for come from tools/ryanrender.h2m.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(RYAN_DOC_DIR "${CMAKE_INSTALL_FULL_DOCDIR}")
  set(RYAN_FARM_DIR "${CMAKE_INSTALL_FULL_DATADIR}/ryanrender/farm")
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/tools/ryanrender.h2m.in
                 ${CMAKE_CURRENT_BINARY_DIR}/ryanrender.h2m @ONLY)
  set(_man ${CMAKE_CURRENT_BINARY_DIR}/ryanrender.1)
  add_custom_command(
    OUTPUT ${_man}
    COMMAND ${HELP2MAN} --no-info --section=1 --include=${CMAKE_CURRENT_BINARY_DIR}/ryanrender.h2m
            "--name=batch ray tracer for non-linear projections (Coleman & Singh, RYAN)"
            --output=${_man} $<TARGET_FILE:ryanrender>
    DEPENDS ryanrender ${CMAKE_CURRENT_BINARY_DIR}/ryanrender.h2m
    COMMENT "Generating the man page ryanrender.1 with help2man"
    VERBATIM)
  add_custom_target(ryanrender_man ALL DEPENDS ${_man})
  install(FILES ${_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (tools/install-deps.sh installs help2man)")
endif()
set(RYAN_HAVE_MAN_PAGE ${HELP2MAN})

install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
file(GLOB _docs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/docs/*.md)
install(FILES ${_docs} DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES tools/farm/ryanrender.openjd.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/ryanrender/farm)
install(PROGRAMS tools/farm/ryanrender.slurm.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/ryanrender/farm)
