# Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit.
#
# The C codec as static libraries. From a firmware project:
#   add_subdirectory(path/to/generated/c gcu)
#   target_link_libraries(firmware PRIVATE gcu::gcu)
# gcu::reflect (field tables by name, for tools and tests) is optional.
# -DGCU_NO_V0_1=ON leaves out protocol V0.1 (version byte 1): a smaller codec.
cmake_minimum_required(VERSION 3.13)
project(gcu VERSION 2.0.6 DESCRIPTION "XF GCU Private Protocol codec (protocols V0.1, V0.2)" LANGUAGES C)

add_library(gcu STATIC gcu.c gcu.h)
add_library(gcu::gcu ALIAS gcu)
target_include_directories(gcu PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
set_target_properties(gcu PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF PUBLIC_HEADER gcu.h)
option(GCU_NO_V0_1 "leave out protocol V0.1" OFF)
if(GCU_NO_V0_1)
  target_compile_definitions(gcu PUBLIC GCU_NO_V0_1)
endif()

add_library(gcu_reflect STATIC gcu_reflect.c gcu_reflect.h)
add_library(gcu::reflect ALIAS gcu_reflect)
target_link_libraries(gcu_reflect PUBLIC gcu)
set_target_properties(gcu_reflect PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF PUBLIC_HEADER gcu_reflect.h)

include(GNUInstallDirs)
install(TARGETS gcu gcu_reflect
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
