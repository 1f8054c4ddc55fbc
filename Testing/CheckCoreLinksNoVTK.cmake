# SPDX-License-Identifier: BSD-3-Clause
# cmake -DLIBRARY=path -P CheckCoreLinksNoVTK.cmake: fails when the core library depends on a VTK or
# ParaView library, or when its dependencies cannot be read (so that the check cannot pass vacuously).
find_program(READELF readelf REQUIRED)
execute_process(COMMAND "${READELF}" -d "${LIBRARY}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT dynamic MATCHES "NEEDED")
  message(FATAL_ERROR "cannot read the dependencies of ${LIBRARY}")
endif()
string(REGEX MATCHALL "Shared library: \\[[^]]*\\]" needed "${dynamic}")
foreach(library IN LISTS needed)
  if(library MATCHES "[Vv][Tt][Kk]|[Pp]ara[Vv]iew")
    message(FATAL_ERROR "${LIBRARY} depends on ${library}")
  endif()
endforeach()
message(STATUS "core dependencies: ${needed}")
