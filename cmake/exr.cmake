# OpenEXR output of tp3-dump (--exr FILE.exr: the frame rendered into a 32-bit float target,
# written without quantisation) through tinyexr (Debian: libtinyexr-dev). Include after
# add_executable(tp3-dump ...). Without this file tp3-dump still builds; --exr then says so.
find_package(tinyexr CONFIG REQUIRED)
target_link_libraries(tp3-dump PRIVATE tinyexr::tinyexr)
target_compile_definitions(tp3-dump PRIVATE TP3_HAVE_TINYEXR=1)
