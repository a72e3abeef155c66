# Run by `cmake --install` (component python): writes the installed package's _build_info.py,
# which finds the installed `decel` command relative to the package folder, so that the prefix
# may be moved as a whole. Set by the caller: DECEL_PY_DEST (package folder, relative to the
# prefix or absolute), DECEL_BINDIR (relative to the prefix), DECEL_VERSION.
if(IS_ABSOLUTE "${DECEL_PY_DEST}")
  set(pkg "${DECEL_PY_DEST}")
else()
  set(pkg "${CMAKE_INSTALL_PREFIX}/${DECEL_PY_DEST}")
endif()
file(RELATIVE_PATH rel "${pkg}" "${CMAKE_INSTALL_PREFIX}/${DECEL_BINDIR}/decel")
set(out "$ENV{DESTDIR}${pkg}/_build_info.py")
message(STATUS "Installing: ${out}")
file(WRITE "${out}" "# Written by cmake --install (bindings/python/install_build_info.cmake).
import os as _os

DECEL_BINARY = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), r\"${rel}\"))
VERSION = \"${DECEL_VERSION}\"
")
