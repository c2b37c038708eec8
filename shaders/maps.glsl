// The Lighting maps chapter's material.diffuse, .specular and .emission: sampled at the
// fragment's texture coordinates, their texels in place of the material's colours
// (src/lighting/map_texels.h's withMapTexels). MAPS (a PipelineKey constant) says which maps
// the draw has; the units are phonglab's (src/render/map_texture.h), set when the program is
// built. TEX_COORDS (a PipelineKey constant too): the stages pass the texture coordinates on,
// for the maps or the uv view.
#if MAPS != 0
uniform sampler2D diffuseMap;
uniform sampler2D specularMap;
uniform sampler2D emissionMap;
#endif

struct MapTexels {
    vec3 diffuse;
    vec3 specular;
    vec3 emission;
};

// Every map the draw has, sampled at uv (black for one it has not). Called in uniform control
// flow, at the top of main: the level of detail comes from uv's change across the pixel's quad.
MapTexels sampleMaps(vec2 uv) {
    MapTexels t = MapTexels(vec3(0.0), vec3(0.0), vec3(0.0));
#if (MAPS & MAP_DIFFUSE) != 0
    t.diffuse = texture(diffuseMap, uv).rgb;
#endif
#if (MAPS & MAP_SPECULAR) != 0
    t.specular = texture(specularMap, uv).rgb;
#endif
#if (MAPS & MAP_EMISSION) != 0
    t.emission = texture(emissionMap, uv).rgb;
#endif
    return t;
}

Material withMapTexels(Material m, MapTexels t, vec3 tint) {
#if (MAPS & MAP_DIFFUSE) != 0
    m.ambientColor = t.diffuse * tint;
    m.diffuseColor = t.diffuse * tint;
#endif
#if (MAPS & MAP_SPECULAR) != 0
    m.specularColor = t.specular * tint;
#endif
    return m;
}
