package rt.scene;

import rt.math.Affine;

/**
 * The triangles ({@code ts i j k}) of one model, or of the top level, that share one CMT, in
 * input order, as flat sequences rather than an object per triangle: per triangle its three
 * vertex indices, its material (an index into {@link Scene#materials()}) and the input line
 * that defined it (the last two as runs: mostly one material, and line after line).
 */
public final class Triangles {
    private final Affine transform;
    private final int count;
    private final IntChunks corners;
    private final IntRuns materials, lines;

    /** Triangle t has corners 3t..3t+2, material t and line t; the sequences are handed over, not copied. */
    public Triangles(Affine transform, int count, IntChunks corners, IntRuns materials, IntRuns lines) {
        if (corners.size() < 3 * count || materials.size() < count || lines.size() < count) {
            throw new IllegalArgumentException("triangle data too short");
        }
        this.transform = transform;
        this.count = count;
        this.corners = corners;
        this.materials = materials;
        this.lines = lines;
    }

    /** The CMT current at these triangles' lines. */
    public Affine transform() { return transform; }

    public int count() { return count; }

    /** Vertex index of corner k (0, 1, 2: i, j, k of the line) of triangle t. */
    public int corner(int t, int k) { return corners.get(3 * t + k); }

    /** Index into {@link Scene#materials()} of the material current at triangle t's line. */
    public int material(int t) { return materials.get(t); }

    /** The 1-based input line of triangle t. */
    public int line(int t) { return lines.get(t); }
}
