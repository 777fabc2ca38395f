# Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
#
# The C codec as static libraries. From a firmware project:
#   add_subdirectory(path/to/generated/c gcu)
#   target_link_libraries(firmware PRIVATE gcu::gcu)
# gcu::reflect (field tables by name, for tools and tests) is optional: a project that adds
# this folder builds it only when one of its targets links gcu::reflect, or with
# -DGCU_BUILD_REFLECT=ON (the default when this folder is the top-level project).
# -DGCU_NO_V0_1=ON leaves out protocol V0.1 (version byte 1): a smaller codec.
cmake_minimum_required(VERSION 3.13)
# VERSION: the codec's own (templates/c/language.yaml); it implements document V2.0.6.
# SPDX-License-Identifier: MIT OR Apache-2.0
project(gcu VERSION 0.4.0 DESCRIPTION "XF GCU Private Protocol codec (protocols V0.1, V0.2, document V2.0.6)" LANGUAGES C)

add_library(gcu STATIC gcu.c gcu_status.c gcu_stream.c gcu_time.c gcu.h gcu_internal.h)
add_library(gcu::gcu ALIAS gcu)
target_include_directories(gcu PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
set_target_properties(gcu PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF PUBLIC_HEADER gcu.h)
option(GCU_NO_V0_1 "leave out protocol V0.1" OFF)
if(GCU_NO_V0_1)
  target_compile_definitions(gcu PUBLIC GCU_NO_V0_1)
endif()

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(GCU_TOP_LEVEL ON)
else()
  set(GCU_TOP_LEVEL OFF)
endif()
option(GCU_BUILD_REFLECT "build gcu_reflect (field tables by name) with every build, and install it" ${GCU_TOP_LEVEL})
if(GCU_BUILD_REFLECT)
  add_library(gcu_reflect STATIC gcu_reflect.c gcu_reflect_find.c gcu_reflect.h)
else()
  add_library(gcu_reflect STATIC EXCLUDE_FROM_ALL gcu_reflect.c gcu_reflect_find.c gcu_reflect.h)
endif()
add_library(gcu::reflect ALIAS gcu_reflect)
target_link_libraries(gcu_reflect PUBLIC gcu)
set_target_properties(gcu_reflect PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF PUBLIC_HEADER gcu_reflect.h)

include(GNUInstallDirs)
install(TARGETS gcu
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(GCU_BUILD_REFLECT)
  install(TARGETS gcu_reflect
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
