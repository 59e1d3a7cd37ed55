# The layers of fbverify, one library per folder of src/ (docs/architecture.md). fbv_layer(NAME
# DEPENDS ... LINK ...) makes fbv_NAME from src/NAME/*.cpp (an INTERFACE library when the layer is
# headers only) and links the layers it depends on. The same table is what the layer check reads
# (cmake/check_layers.cmake, the ctest Layers.IncludesFollowTheLayers): a file of a layer includes
# the headers of its own layer and of the layers below it, nothing above or beside.

include(GNUInstallDirs)

set_property(GLOBAL PROPERTY FBV_LAYER_TABLE "")

# PROGRAM EXE makes the layer the executable EXE instead of a library (the command line), installed
# to bin/. A library layer is installed with its headers (include/fbv/NAME/) into the export set
# fbverifyTargets as fbverify::NAME (cmake/fbverifyConfig.cmake.in), unless NOT_EXPORTED: a layer
# whose dependencies the package's consumers could not find the same way (docs/install.md).
function(fbv_layer name)
  cmake_parse_arguments(LAYER "NOT_EXPORTED" "PROGRAM" "DEPENDS;LINK" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(LAYER_PROGRAM)
    add_executable(${LAYER_PROGRAM} ${sources})
    set(scope PRIVATE)
  elseif(sources)
    add_library(fbv_${name} STATIC ${sources})
    set(scope PUBLIC)
  else()
    add_library(fbv_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  set(below ${name})
  set(links)
  foreach(dependency IN LISTS LAYER_DEPENDS)
    get_property(known GLOBAL PROPERTY FBV_LAYER_${dependency}_BELOW SET)
    if(NOT known)
      message(FATAL_ERROR "layer ${name} depends on ${dependency}, which is not declared before it")
    endif()
    get_property(dependency_below GLOBAL PROPERTY FBV_LAYER_${dependency}_BELOW)
    list(APPEND below ${dependency_below})
    list(APPEND links fbv_${dependency})
  endforeach()
  set(target fbv_${name})
  if(LAYER_PROGRAM)
    set(target ${LAYER_PROGRAM})
  endif()
  target_link_libraries(${target} ${scope} ${links} ${LAYER_LINK})
  if(LAYER_PROGRAM)
    install(TARGETS ${LAYER_PROGRAM} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  elseif(NOT LAYER_NOT_EXPORTED)
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
    install(TARGETS ${target} EXPORT fbverifyTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/include/fbv/${name})
      install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/fbv/${name} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fbv)
    endif()
  endif()
  list(REMOVE_DUPLICATES below)
  set_property(GLOBAL PROPERTY FBV_LAYER_${name}_BELOW ${below})
  string(REPLACE ";" "," below_text "${below}")
  set_property(GLOBAL APPEND PROPERTY FBV_LAYER_TABLE "${name}=${below_text}")
endfunction()

# Writes the table (one `layer=itself,layers,below` per line) for the layer check.
function(fbv_write_layer_table file)
  get_property(table GLOBAL PROPERTY FBV_LAYER_TABLE)
  string(REPLACE ";" "\n" text "${table}")
  file(WRITE ${file} "${text}\n")
endfunction()

# Writes what TARGET links, itself included: every library reached through the libraries it
# links, one per line (imported targets by name, files by path), for the link check
# (cmake/check_link_closure.cmake).
function(fbv_write_link_closure target file)
  set(seen)
  set(pending ${target})
  while(pending)
    list(POP_FRONT pending library)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" library "${library}")
    if(library IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${library})
    if(TARGET ${library})
      get_target_property(links ${library} INTERFACE_LINK_LIBRARIES)
      if(links)
        list(APPEND pending ${links})
      endif()
    endif()
  endwhile()
  string(REPLACE ";" "\n" text "${seen}")
  file(WRITE ${file} "${text}\n")
endfunction()
