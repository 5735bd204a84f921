# Helpers shared by every module's CMakeLists.txt.

# faultline_warnings(<target>): the project's warning set; errors when FAULTLINE_WERROR.
function(faultline_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion -Wimplicit-fallthrough)
  if(FAULTLINE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# faultline_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...] [EXPORT])
# One library per module, alias faultline::<name>, public headers in include/. EXPORT adds
# it to the one installed package (faultlineTargets, components by EXPORT_NAME).
function(faultline_module name)
  cmake_parse_arguments(ARG "EXPORT" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(faultline_${name} ${ARG_SOURCES})
  add_library(faultline::${name} ALIAS faultline_${name})
  set_target_properties(faultline_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME faultline_${name})
  target_include_directories(faultline_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(faultline_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_features(faultline_${name} PUBLIC cxx_std_20)
  faultline_warnings(faultline_${name})
  if(ARG_EXPORT)
    install(TARGETS faultline_${name} EXPORT faultlineTargets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()
