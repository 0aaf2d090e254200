# Through pkg-config: Debian's OpenImageIO CMake package also demands the
# command-line tools (openimageio-tools), which murk does not need.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_library(murk_image image_io.cpp)
add_library(murk::image ALIAS murk_image)
target_include_directories(murk_image PUBLIC ${MURK_INCLUDE_ROOT})
find_package(ZLIB REQUIRED)  # PNG frames written directly (image_io.cpp)
target_link_libraries(murk_image PRIVATE PkgConfig::OIIO ZLIB::ZLIB murk::warnings)
