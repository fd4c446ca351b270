# cmake --install BUILD --prefix DIR: the programs in DIR/bin with what they read beside them
# (engine/io/program_files.h): shaders/ (the SPIR-V, and the GLSL that key v compiles) and
# textures/. Such a tree can be copied anywhere (a Windows build's .exe are self-contained but
# for the Vulkan loader); the build tree's own paths are compiled in only as the last resort.
set(TP3_INSTALLED tp3 tp3-dump)
if(TARGET tp3-bench)
  list(APPEND TP3_INSTALLED tp3-bench)
endif()
install(TARGETS ${TP3_INSTALLED} RUNTIME DESTINATION bin)
install(DIRECTORY ${TP3_SHADER_DIR}/ DESTINATION bin/shaders FILES_MATCHING PATTERN "*.spv")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/shaders/ DESTINATION bin/shaders)
install(FILES ${CMAKE_SOURCE_DIR}/textures/de.png ${CMAKE_SOURCE_DIR}/textures/echiquier.png
        DESTINATION bin/textures)

# The installed tree draws the build's frame and reads its own files, not the build's: a
# broken copy of one of them must fail, naming the copy (tests/install_layout.cmake).
if(TP3_BUILD_TESTS AND TARGET tp3_png_compare)
  add_test(NAME install_layout COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
           -DPREFIX=${CMAKE_BINARY_DIR}/install-test "-DRUN=${TP3_RUN}" -DEXE=${CMAKE_EXECUTABLE_SUFFIX}
           "-DCOMPARE=${TP3_RUN}$<TARGET_FILE:tp3_png_compare>" "-DDUMP=${TP3_RUN}$<TARGET_FILE:tp3-dump>"
           -P ${CMAKE_SOURCE_DIR}/tests/install_layout.cmake)
  set_tests_properties(install_layout PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}" TIMEOUT 300)
endif()
