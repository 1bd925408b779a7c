# Sourced by the oracle tests: require_node PACKAGE exits the test when node or the npm PACKAGE
# (installed into tests/tangents/node_modules by scripts/setup) is missing: skipped (77) on a
# developer's machine, failed in CI, where nothing may skip silently.
require_node() {
    local here
    here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
    if ! command -v node >/dev/null || [ ! -d "$here/node_modules/$1" ]; then
        echo "node and the npm package $1 (in $here/node_modules) are not installed; run scripts/setup"
        [ "${CI:-}" = "true" ] && exit 1
        exit 77
    fi
}
