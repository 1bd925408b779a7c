#!/usr/bin/env bash
# The installed tree as a user has it: install_test.sh CASE BUILD_DIR WORK_DIR, with the build's
# facts in BV_* variables (tests/install/CMakeLists.txt).
#   prefix        `cmake --install BUILD_DIR --prefix WORK_DIR/prefix`; the files in their places,
#                 the library's SONAME and exports (bv_* alone, every function of bumpview.h),
#                 and the installed command run from another directory
#   pkg_config    samples/render_to_png.c built with `cc $(pkg-config --cflags --libs bumpview)`
#   find_package  the same built by a CMake project with find_package(bumpview CONFIG REQUIRED)
#   deb           `cpack -G DEB` of the build: its control fields and files; unpacked into a
#                 scratch root, the sample built against it through pkg-config
# Each program renders DamagedHelmet, which must match the golden within 40 dB.
set -u
case_name=$1
build=$2
work=$3
prefix=$work/prefix
libdir=$prefix/$BV_LIBDIR
asset=$BV_ASSETS_DIR/DamagedHelmet/glTF-Binary/DamagedHelmet.glb
golden=$BV_SOURCE_DIR/tests/golden/DamagedHelmet-pbr-rgb8-lit-160x120.png
sample=$BV_SOURCE_DIR/samples/render_to_png.c
read -r -a flags <<<"${BV_FLAGS:-}"

if [ ! -f "$asset" ]; then
    echo "skipped: the shared assets are not at $BV_ASSETS_DIR"
    exit 77
fi

failures=0
fail() { echo "FAIL [install.$case_name]: $*" >&2; failures=$((failures + 1)); }
finish() {
    [ "$failures" -eq 0 ] && echo "install.$case_name: passed"
    [ "$failures" -eq 0 ]
    exit
}

# is_png FILE WIDTHxHEIGHT: a PNG of that size (the IHDR chunk, bytes 16..23, big-endian).
is_png() {
    local b
    [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || return 1
    b=($(od -An -tu1 -j16 -N8 "$1"))
    [ "$(( (b[0] << 24) | (b[1] << 16) | (b[2] << 8) | b[3] ))x$(( (b[4] << 24) | (b[5] << 16) | (b[6] << 8) | b[7] ))" = "$2" ]
}

# check_render PROGRAM DIR [BUMPVIEW]: the program renders the helmet as samples/render_to_png
# does, and the installed command's diff finds it within 40 dB of the golden.
check_render() {
    local program=$1 dir=$2 bumpview=${3:-$prefix/bin/bumpview}
    rm -f "$dir/helmet.png"
    if ! "$program" "$asset" "$dir/helmet.png" 160 120 1 >"$dir/render.txt" 2>&1; then
        fail "$program: exit $?: $(cat "$dir/render.txt")"
    elif ! is_png "$dir/helmet.png" 160x120; then
        fail "$dir/helmet.png is not a 160x120 PNG"
    elif ! "$bumpview" diff "$dir/helmet.png" "$golden" --threshold 40 >"$dir/diff.txt" 2>&1; then
        fail "against $golden: $(cat "$dir/diff.txt")"
    fi
}

# build_with_pkg_config PKG_CONFIG_DIR PROGRAM: samples/render_to_png.c built as the README's
# users would, warnings as errors.
build_with_pkg_config() {
    local pc_flags
    read -r -a pc_flags <<<"$(PKG_CONFIG_PATH=$1 "$BV_PKG_CONFIG" --cflags --libs bumpview)"
    if ! "$BV_CC" -std=c17 -Wall -Wextra -Wpedantic -Werror "${flags[@]}" "$sample" "${pc_flags[@]}" \
            -o "$2" >"$2.txt" 2>&1; then
        fail "$BV_CC ${pc_flags[*]}: $(cat "$2.txt")"
        return 1
    fi
}

# needs_library PROGRAM: the program loads the installed libbumpview (not a static copy).
needs_library() {
    readelf -d "$1" | grep -q "NEEDED.*\[libbumpview\.so\.$BV_SOVERSION\]" ||
        fail "$1 does not load libbumpview.so.$BV_SOVERSION: $(readelf -d "$1" | grep NEEDED)"
}

unset DESTDIR
case $case_name in
prefix)
    rm -rf "$prefix" "$work/elsewhere"
    mkdir -p "$work"
    if ! "$BV_CMAKE" --install "$build" --prefix "$prefix" >"$work/install.txt" 2>&1; then
        fail "cmake --install: $(cat "$work/install.txt")"
        finish
    fi
    for file in bin/bumpview include/bumpview.h \
                "$BV_LIBDIR/libbumpview.so" "$BV_LIBDIR/libbumpview.so.$BV_SOVERSION" \
                "$BV_LIBDIR/libbumpview.so.$BV_VERSION" "$BV_LIBDIR/pkgconfig/bumpview.pc" \
                "$BV_LIBDIR/cmake/bumpview/bumpviewConfig.cmake" \
                "$BV_LIBDIR/cmake/bumpview/bumpviewConfigVersion.cmake" \
                "$BV_LIBDIR/cmake/bumpview/bumpviewTargets.cmake" share/doc/bumpview/install.md; do
        [ -e "$prefix/$file" ] || fail "$file not installed"
    done
    library=$libdir/libbumpview.so.$BV_VERSION
    soname=$(readelf -d "$library" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
    [ "$soname" = "libbumpview.so.$BV_SOVERSION" ] || fail "SONAME '$soname', expected libbumpview.so.$BV_SOVERSION"
    # Exports: the functions of bumpview.h, every one, and nothing else.
    nm -D --defined-only "$library" | awk '{ print $NF }' | sort -u >"$work/exported.txt"
    grep -v '^bv_' "$work/exported.txt" >"$work/stray.txt" &&
        fail "exports beyond bv_*: $(head -20 "$work/stray.txt" | tr '\n' ' ')"
    grep -oE '\bbv_[a-z0-9_]+\(' "$prefix/include/bumpview.h" | tr -d '(' | sort -u >"$work/declared.txt"
    missing=$(comm -23 "$work/declared.txt" "$work/exported.txt")
    [ -z "$missing" ] || fail "declared in bumpview.h, not exported: $missing"
    extra=$(comm -13 "$work/declared.txt" "$work/exported.txt")
    [ -z "$extra" ] || fail "exported, not in bumpview.h: $extra"
    echo "libbumpview exports $(wc -l <"$work/exported.txt") symbols"
    # The installed command carries its shaders and modules: it renders from any directory.
    mkdir -p "$work/elsewhere"
    if ! (cd "$work/elsewhere" && "$prefix/bin/bumpview" shot "$asset" -o shot.png --size 64x48 >out.txt 2>&1); then
        fail "bin/bumpview shot: $(cat "$work/elsewhere/out.txt")"
    elif ! is_png "$work/elsewhere/shot.png" 64x48; then
        fail "bin/bumpview shot wrote no 64x48 PNG"
    fi
    ;;
pkg_config)
    dir=$work/pkg-config
    rm -rf "$dir"
    mkdir -p "$dir"
    export PKG_CONFIG_PATH=$libdir/pkgconfig
    version=$("$BV_PKG_CONFIG" --modversion bumpview 2>&1)
    [ "$version" = "$BV_VERSION" ] || fail "pkg-config --modversion: $version"
    build_with_pkg_config "$libdir/pkgconfig" "$dir/render_to_png" || finish
    needs_library "$dir/render_to_png"
    LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} check_render "$dir/render_to_png" "$dir"
    ;;
find_package)
    dir=$work/find-package
    rm -rf "$dir"
    mkdir -p "$dir/source"
    cat >"$dir/source/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.16)
project(render_to_png_user C)
find_package(bumpview $BV_VERSION CONFIG REQUIRED)
add_executable(render_to_png "$sample")
target_compile_options(render_to_png PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(render_to_png PRIVATE bumpview::bumpview)
EOF
    if ! "$BV_CMAKE" -S "$dir/source" -B "$dir/build" -G "$BV_GENERATOR" -DCMAKE_BUILD_TYPE=Release \
            -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_C_COMPILER="$BV_CC" \
            -DCMAKE_C_FLAGS="${flags[*]}" -DCMAKE_EXE_LINKER_FLAGS="${flags[*]}" \
            >"$dir/configure.txt" 2>&1 ||
        ! "$BV_CMAKE" --build "$dir/build" >"$dir/build.txt" 2>&1; then
        fail "the find_package project: $(cat "$dir/configure.txt" "$dir/build.txt" 2>/dev/null)"
        finish
    fi
    found=$(sed -n 's/^bumpview_DIR:PATH=//p' "$dir/build/CMakeCache.txt")
    [ "$found" = "$libdir/cmake/bumpview" ] || fail "find_package found bumpview in '$found', not under $prefix"
    needs_library "$dir/build/render_to_png"
    # No LD_LIBRARY_PATH: the imported target's RPATH finds the library.
    check_render "$dir/build/render_to_png" "$dir"
    ;;
deb)
    dir=$work/deb
    rm -rf "$dir"
    mkdir -p "$dir"
    if ! "$BV_CPACK" -G DEB --config "$build/CPackConfig.cmake" -B "$dir/package" >"$dir/cpack.txt" 2>&1; then
        fail "cpack -G DEB: $(cat "$dir/cpack.txt")"
        finish
    fi
    deb=$(ls "$dir/package/bumpview_${BV_VERSION}_"*.deb 2>/dev/null)
    if [ ! -f "$deb" ]; then
        fail "no bumpview_${BV_VERSION}_*.deb: $(ls "$dir/package")"
        finish
    fi
    [ "$(dpkg-deb -f "$deb" Package)" = bumpview ] || fail "Package: $(dpkg-deb -f "$deb" Package)"
    [ "$(dpkg-deb -f "$deb" Version)" = "$BV_VERSION" ] || fail "Version: $(dpkg-deb -f "$deb" Version)"
    depends=$(dpkg-deb -f "$deb" Depends)
    for package in libc6 libegl1 libpng16-16; do
        [[ $depends == *"$package"* ]] || fail "Depends lacks $package: $depends"
    done
    dpkg-deb -c "$deb" | awk '{ print $6 }' >"$dir/contents.txt"
    for file in ./usr/bin/bumpview ./usr/include/bumpview.h "./usr/$BV_LIBDIR/libbumpview.so" \
                "./usr/$BV_LIBDIR/libbumpview.so.$BV_SOVERSION" "./usr/$BV_LIBDIR/libbumpview.so.$BV_VERSION" \
                "./usr/$BV_LIBDIR/pkgconfig/bumpview.pc" "./usr/$BV_LIBDIR/cmake/bumpview/bumpviewConfig.cmake" \
                "./usr/$BV_LIBDIR/cmake/bumpview/bumpviewTargets.cmake"; do
        grep -qxF "$file" "$dir/contents.txt" || fail "the package lacks $file"
    done
    # Unpacked into a scratch root, where the .pc file finds its prefix from its own place.
    dpkg-deb -x "$deb" "$dir/root"
    build_with_pkg_config "$dir/root/usr/$BV_LIBDIR/pkgconfig" "$dir/render_to_png" || finish
    LD_LIBRARY_PATH=$dir/root/usr/$BV_LIBDIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} \
        check_render "$dir/render_to_png" "$dir" "$dir/root/usr/bin/bumpview"
    ;;
*)
    fail "unknown case"
    ;;
esac
finish
