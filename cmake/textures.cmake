# The texture maker tool (tools/) and anything textures need at build time.
# The build does not run it: textures/de.png and textures/echiquier.png are its committed output
# (regenerate with `tp3-make-textures`, which writes them byte for byte the same).
add_executable(tp3-make-textures tools/make_textures.cpp tools/texture_art.cpp)
target_compile_options(tp3-make-textures PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3-make-textures PRIVATE tp3_cli)
