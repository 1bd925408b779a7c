/* Internal: the findings of an inspection, drawn from its measures. */
#ifndef BV_INSPECT_FINDINGS_H
#define BV_INSPECT_FINDINGS_H

#include "model/gltf_facts.h"
#include "inspect_report.h"
#include "model/scene_data.h"

/* A problem of this share or more of a primitive's triangles, corners or vertices, or of a
 * map's texels, is a warning; a smaller one a note. */
#define BVI_WARNING_SHARE 0.01
/* Normal-map texels off unit length are renormalized and cost little; only a map of which a
 * tenth or more is off (not 2c - 1 encoded at all) gets a warning. Compression alone puts 1% to
 * 2% of a map past 0.1 (measured: DamagedHelmet's JPEG 1.0%, Avocado's PNG 1.7%). */
#define BVI_NOT_UNIT_WARNING_SHARE 0.1

/* Adds the findings of the measured report (`data`: the scene as loaded, for the materials;
 * `facts`: the loader's, for what it does not draw). */
void bvi_inspect_find(bvi_inspect_owner *owner, const bvi_scene_data *data);

#endif
