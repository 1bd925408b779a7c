/* Internal: what each glTF extension that bumpview does not support means for its render. */
#ifndef BV_INSPECT_EXTENSIONS_H
#define BV_INSPECT_EXTENSIONS_H

/* One line for people: what is not drawn, or drawn otherwise, when `name` is ignored. */
const char *bvi_extension_effect(const char *name);

#endif
