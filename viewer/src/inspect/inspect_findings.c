/* From measures to findings. Warnings are problems of the asset (it renders wrong here or in
 * other glTF viewers, or breaks a rule of glTF); notes are facts worth knowing, including what
 * bumpview itself does not draw. */
#include "inspect_findings.h"

#include <stdio.h>

static double percent(uint64_t part, uint64_t whole)
{
    return whole ? 100.0 * (double)part / (double)whole : 0.0;
}

static bv_finding_severity by_share(uint64_t part, uint64_t whole, double warning_share)
{
    return (double)part >= warning_share * (double)whole ? BV_FINDING_WARNING : BV_FINDING_NOTE;
}

/* The primitive's normals and triangles, whether it is normal-mapped or not. */
static void find_in_geometry(bvi_inspect_owner *owner, const bv_inspect_primitive *p,
                             const char *subject, bool triangles)
{
    if (!p->normals_supplied && !triangles) {
        bvi_inspect_add_finding(owner, BV_FINDING_NOTE, BV_FINDING_MISSING_NORMALS, subject,
                                "no NORMAL: points or lines, drawn unlit (glTF gives them no normal)");
    } else if (!p->normals_supplied) {
        bvi_inspect_add_finding(owner, p->normal_mapped || p->tangents_supplied ? BV_FINDING_WARNING : BV_FINDING_NOTE,
                                BV_FINDING_MISSING_NORMALS, subject,
                                "no NORMAL: drawn with flat normals (glTF 3.7.2.1), faceted%s",
                                p->tangents_supplied ? "; its TANGENTs are ignored with them, as glTF says, "
                                                       "and MikkTSpace's drawn instead" : "");
    }
    if (p->zero_normals || p->non_unit_normals) {
        bvi_inspect_add_finding(owner, BV_FINDING_WARNING, BV_FINDING_BAD_NORMALS, subject,
                                "%u zero and %u not unit length of %u normals (glTF requires unit "
                                "normals): shading is dimmed or undefined there",
                                p->zero_normals, p->non_unit_normals, p->vertices);
    }
    if (p->degenerate_triangles) {
        bvi_inspect_add_finding(owner, BV_FINDING_NOTE, BV_FINDING_DEGENERATE_TRIANGLES, subject,
                                "%u of %u triangles (%.2f%%) have no area: they draw nothing and "
                                "have no tangent of their own", p->degenerate_triangles, p->triangles,
                                percent(p->degenerate_triangles, p->triangles));
    }
}

/* The layout of the normal map's UVs. */
static void find_in_uvs(bvi_inspect_owner *owner, const bv_inspect_primitive *p,
                        const char *subject, int texcoord)
{
    if (p->zero_uv_area_triangles) {
        uint32_t triangles = p->triangles - p->degenerate_triangles;
        bvi_inspect_add_finding(owner, by_share(p->zero_uv_area_triangles, triangles, BVI_WARNING_SHARE), BV_FINDING_ZERO_UV_AREA,
                                subject,
                                "%u of %u triangles (%.2f%%) have no area in the normal map's UVs "
                                "(TEXCOORD_%d): no tangent direction there (MikkTSpace takes a "
                                "neighbour's or an arbitrary one), so the map's detail points anywhere",
                                p->zero_uv_area_triangles, triangles,
                                percent(p->zero_uv_area_triangles, triangles), texcoord);
    }
    if (p->mirrored_uv_islands) {
        bvi_inspect_add_finding(owner, BV_FINDING_NOTE, BV_FINDING_MIRRORED_UV_ISLANDS, subject,
                                "%u of %u UV islands are laid out mirrored (tangent w = -1): right "
                                "with MikkTSpace tangents, which flip the bitangent there; wrong in "
                                "tools that ignore w", p->mirrored_uv_islands, p->uv_islands);
    }
}

/* The supplied tangents, against the normals and against MikkTSpace's on the same mesh. */
static void find_in_tangents(bvi_inspect_owner *owner, const bv_inspect_primitive *p,
                             const char *subject)
{
    if (p->non_perpendicular_tangents) {
        bvi_inspect_add_finding(owner, by_share(p->non_perpendicular_tangents, p->vertices, BVI_WARNING_SHARE),
                                BV_FINDING_TANGENTS_NOT_PERPENDICULAR, subject,
                                "%u of %u vertices (%.2f%%) have a supplied tangent over 5 degrees "
                                "from perpendicular to their normal: a skewed tangent frame",
                                p->non_perpendicular_tangents, p->vertices,
                                percent(p->non_perpendicular_tangents, p->vertices));
    }
    if (p->tangent_angle_corners) {
        bvi_inspect_add_finding(owner, by_share(p->tangent_angle_corners, p->compared_corners, BVI_WARNING_SHARE),
                                BV_FINDING_TANGENTS_DISAGREE, subject,
                                "%u of %u corners (%.2f%%) have supplied tangents over %g degrees from "
                                "MikkTSpace's on the same mesh (up to %.1f): maps baked against "
                                "MikkTSpace, glTF's reference, shade wrong there",
                                p->tangent_angle_corners, p->compared_corners,
                                percent(p->tangent_angle_corners, p->compared_corners),
                                (double)owner->report.tangent_threshold_deg, (double)p->tangent_max_angle_deg);
    }
    if (p->tangent_w_corners) {
        bvi_inspect_add_finding(owner, by_share(p->tangent_w_corners, p->compared_corners, BVI_WARNING_SHARE),
                                BV_FINDING_TANGENT_HANDEDNESS, subject,
                                "%u of %u corners (%.2f%%) have a supplied w opposite to their UV "
                                "orientation: the bitangent points the wrong way, so the map's green "
                                "is read upside down there", p->tangent_w_corners, p->compared_corners,
                                percent(p->tangent_w_corners, p->compared_corners));
    }
}

static void find_in_primitive(bvi_inspect_owner *owner, const bv_inspect_primitive *p, int texcoord, bool triangles)
{
    char subject[64];
    snprintf(subject, sizeof subject, "meshes[%d].primitives[%d]", p->mesh, p->primitive);
    find_in_geometry(owner, p, subject, triangles);
    if (!p->normal_mapped) {
        return;
    }
    if (!p->uvs_present) {
        bvi_inspect_add_finding(owner, BV_FINDING_WARNING, BV_FINDING_MISSING_UVS, subject,
                                "normal-mapped, but TEXCOORD_%d, which its normalTexture samples, is "
                                "missing: the normal map is not applied", texcoord);
        return;
    }
    find_in_uvs(owner, p, subject, texcoord);
    find_in_tangents(owner, p, subject);
}

static void find_in_normal_map(bvi_inspect_owner *owner, const bv_inspect_normal_map *m)
{
    const bv_inspect_report *r = &owner->report;
    const char *name = r->images[m->image].name;
    char subject[32];
    snprintf(subject, sizeof subject, "images[%d]", m->image);
    if (m->height_map) {
        bvi_inspect_add_finding(owner, BV_FINDING_WARNING, BV_FINDING_HEIGHT_MAP, subject,
                                "%s is %s: a height map used as a normal map? Read as normals, "
                                "every texel leans toward (1, 1, 1) or away from it", name,
                                m->grey ? "grey everywhere (r = g = b)"
                                        : "grey almost everywhere (channels within 8)");
    }
    if (m->color_tags) {
        bvi_inspect_add_finding(owner, BV_FINDING_WARNING, BV_FINDING_SRGB_TAGGED, subject,
                                "%s claims a colour space (%s): glTF and bumpview read normal maps "
                                "as linear whatever it says, but image editors and engines that "
                                "honour the tag convert it as colour and bend every normal",
                                name, m->color_tag);
    }
    if (m->height_map) {
        return; /* its texels and curl say nothing more */
    }
    if (m->below_horizon) {
        bvi_inspect_add_finding(owner, by_share(m->below_horizon, m->texels, BVI_WARNING_SHARE), BV_FINDING_BELOW_HORIZON, subject,
                                "%llu of %llu texels (%.2f%%) of %s point below the surface (z < 0): "
                                "not a tangent-space normal map, or damaged there",
                                (unsigned long long)m->below_horizon, (unsigned long long)m->texels,
                                percent(m->below_horizon, m->texels), name);
    }
    if (m->far_from_unit) {
        /* Most of them unit with blue as b / 255: say how the map was written. */
        bool unsigned_z = m->unit_as_unsigned_z * 10 >= m->far_from_unit * 9;
        bvi_inspect_add_finding(owner, by_share(m->far_from_unit, m->texels, BVI_NOT_UNIT_WARNING_SHARE),
                                BV_FINDING_NOT_UNIT_TEXELS, subject,
                                "%llu of %llu texels (%.2f%%) of %s are over 0.1 from unit length as "
                                "2c - 1%s (they are renormalized)",
                                (unsigned long long)m->far_from_unit, (unsigned long long)m->texels,
                                percent(m->far_from_unit, m->texels), name,
                                unsigned_z ? ": its blue is written as z = b / 255, not glTF's "
                                             "2b / 255 - 1, so steep normals tilt too far and "
                                             "point below the surface"
                                           : ": compression noise, damage, or not so encoded");
    }
    if (m->green == BV_GREEN_DIRECTX) {
        bvi_inspect_add_finding(owner, BV_FINDING_WARNING, BV_FINDING_GREEN_CONVENTION, subject,
                                "%s: green points down (-Y, DirectX's convention) by the curl test "
                                "(confidence %.2f); glTF wants +Y: bumps render as dents. Flip its "
                                "green channel (bumpview shot --flip-green previews that)",
                                name, m->green_confidence);
    } else if (m->green == BV_GREEN_UNDETERMINED) {
        bvi_inspect_add_finding(owner, BV_FINDING_NOTE, BV_FINDING_GREEN_CONVENTION, subject,
                                "%s: green convention undetermined (confidence %.2f, under %.2f): "
                                "the map integrates clearly neither way (relief along one axis only, "
                                "noise, or parts baked in either convention)",
                                name, m->green_confidence, r->green_min_confidence);
    }
}

static void find_in_file(bvi_inspect_owner *owner)
{
    const bv_inspect_report *r = &owner->report;
    for (uint32_t i = 0; i < r->extension_count; i++) {
        const bv_inspect_extension *e = &r->extensions[i];
        if (!e->supported) {
            bvi_inspect_add_finding(owner, BV_FINDING_NOTE, BV_FINDING_UNSUPPORTED_EXTENSION, e->name,
                                    "%s is not supported and ignored: %s", e->name, e->effect);
        }
    }
}

void bvi_inspect_find(bvi_inspect_owner *owner, const bvi_scene_data *data)
{
    const bv_inspect_report *r = &owner->report;
    find_in_file(owner);
    for (uint32_t i = 0; i < r->primitive_count; i++) {
        const bvi_primitive *p = &data->primitives[i];
        int texcoord = p->material >= 0 ? data->materials[p->material].normal_texture.texcoord : 0;
        find_in_primitive(owner, &r->primitives[i], texcoord, p->mode == BVI_MODE_TRIANGLES);
    }
    for (uint32_t i = 0; i < r->normal_map_count; i++) {
        find_in_normal_map(owner, &r->normal_maps[i]);
    }
}
