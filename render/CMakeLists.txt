# swarm3d_render: OSMesa context, scene renderer, text overlay and PNG writer.
