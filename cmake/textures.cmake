# The texture maker tool (tools/) and anything textures need at build time.
