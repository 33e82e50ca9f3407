# Writes ${FORMATION_STANDARD_DRONE_CC}: src/standard_drone.cc.in with models/drone.xml in it.
# Included by src/CMakeLists.txt; scripts/fuzz.sh runs it with cmake -P.
get_filename_component(FORMATION_ROOT ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)
set(FORMATION_DRONE_XML ${FORMATION_ROOT}/models/drone.xml)
file(READ ${FORMATION_DRONE_XML} FORMATION_DRONE_XML_TEXT)
configure_file(${CMAKE_CURRENT_LIST_DIR}/standard_drone.cc.in ${FORMATION_STANDARD_DRONE_CC}
               @ONLY)
