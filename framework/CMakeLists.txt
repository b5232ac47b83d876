# The actor framework: knows nothing of navigation.
find_package(CycloneDDS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Messages are defined once, in IDL; idlc generates the C types and their
# DDS type descriptors, which C++ code uses directly.
idlc_generate(TARGET feudalnav_framework_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/framework.idl WARNINGS no-implicit-extensibility)

get_target_property(FEUDALNAV_IDL_SOURCES feudalnav_framework_idl INTERFACE_SOURCES)

# Embeds a text file as `const char SYMBOL[]` in a generated source file, so
# that the IDL travels with the binary as the schema of MCAP files and of
# Foxglove channels (idl_schema.hpp). Used by actors/ for nav.idl too.
function(feudalnav_embed_text OUT_VAR SYMBOL FILE)
  file(READ ${FILE} content)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${SYMBOL}.cpp)
  file(WRITE ${out}.in "extern const char ${SYMBOL}[];\nconst char ${SYMBOL}[] = R\"fnidl(${content})fnidl\";\n")
  configure_file(${out}.in ${out} COPYONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FILE})
  set(${OUT_VAR} ${out} PARENT_SCOPE)
endfunction()
feudalnav_embed_text(FEUDALNAV_FRAMEWORK_IDL_TEXT feudalnav_framework_idl_text ${CMAKE_CURRENT_SOURCE_DIR}/idl/framework.idl)
# MCAP chunks are zstd-compressed and CRC-32 checked (zlib's crc32).
find_library(FEUDALNAV_ZSTD_LIBRARY zstd REQUIRED)
find_package(ZLIB REQUIRED)
# The Foxglove server and the monitor page (web_server.cpp): header-only
# websocketpp on standalone asio; nlohmann_json for the protocol's messages.
find_package(nlohmann_json REQUIRED)
find_path(FEUDALNAV_WEBSOCKETPP_INCLUDE websocketpp/server.hpp REQUIRED)
find_path(FEUDALNAV_ASIO_INCLUDE asio.hpp REQUIRED)
file(GLOB FEUDALNAV_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(feudalnav_framework ${FEUDALNAV_FRAMEWORK_SOURCES} ${FEUDALNAV_IDL_SOURCES} ${FEUDALNAV_FRAMEWORK_IDL_TEXT})
add_library(feudalnav::framework ALIAS feudalnav_framework)
set_target_properties(feudalnav_framework PROPERTIES EXPORT_NAME framework)
target_include_directories(feudalnav_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(feudalnav_framework
  PUBLIC CycloneDDS::ddsc Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE yaml-cpp ${FEUDALNAV_ZSTD_LIBRARY} ZLIB::ZLIB nlohmann_json::nlohmann_json)

# Export so that another project can find_package(feudalnav) and link
# feudalnav::framework (see docs/FRAMEWORK.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS feudalnav_framework EXPORT feudalnavTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/framework.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT feudalnavTargets NAMESPACE feudalnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/feudalnav)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/feudalnavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/feudalnavConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/feudalnav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/feudalnavConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/feudalnavConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/feudalnavConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/feudalnav)

# Example actors: the framework's test subjects and demo graphs. An OBJECT
# library so their static registrations are always linked in.
add_library(feudalnav_example_actors OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/examples/example_actors.cpp)
target_link_libraries(feudalnav_example_actors PUBLIC feudalnav_framework)
target_compile_definitions(feudalnav_example_actors PRIVATE "FEUDALNAV_ACTOR_LIBRARY=\"framework examples\"")

# An outside program in C against the public IDL alone (no FeudalNav code):
# how other tools find and read a run's topics (docs/FRAMEWORK.md, "Topics").
add_executable(feudalnav_outside_reader ${CMAKE_CURRENT_SOURCE_DIR}/examples/outside_reader.c)
target_link_libraries(feudalnav_outside_reader PRIVATE feudalnav_framework_idl CycloneDDS::ddsc)
# An outside program that copies a group's claim to take the group over (tests/cli/claim_takeover.sh).
add_executable(feudalnav_claim_copier ${CMAKE_CURRENT_SOURCE_DIR}/examples/claim_copier.c)
target_link_libraries(feudalnav_claim_copier PRIVATE feudalnav_framework_idl CycloneDDS::ddsc)
