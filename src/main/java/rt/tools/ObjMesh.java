package rt.tools;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * A polygon mesh as read from an OBJ file, in flat arrays: positions, normals, and the
 * triangles (polygons already fanned), three corners each with a position index and a
 * normal index (−1: none given), plus per triangle its material (an index into
 * {@link #materialNames}, −1: none) and its smoothing group ({@link #FLAT}: {@code s off},
 * {@link #SMOOTH_DEFAULT}: before any {@code s} line).
 */
final class ObjMesh {
    /** Smoothing group of faces after {@code s off} / {@code s 0}: shaded flat. */
    static final int FLAT = 0;
    /** Smoothing group of faces before any {@code s} line: smooth, as files without {@code s} lines mean. */
    static final int SMOOTH_DEFAULT = -1;

    double[] pos = new double[3 * 1024];
    int posCount;
    double[] nrm = new double[3 * 256];
    int nrmCount;
    int[] cornerPos = new int[3 * 1024], cornerNrm = new int[3 * 1024];
    int cornerCount;
    int[] triMaterial = new int[1024], triGroup = new int[1024];

    /** {@code usemtl} names in order of first use, and the line of that first use. */
    final List<String> materialNames = new ArrayList<>();
    final List<Integer> materialLines = new ArrayList<>();
    private final Map<String, Integer> materialIndex = new HashMap<>();
    /** {@code mtllib} file names as written, and their lines. */
    final List<String> mtllibs = new ArrayList<>();
    final List<Integer> mtllibLines = new ArrayList<>();

    int triangleCount() { return cornerCount / 3; }

    void addPosition(double x, double y, double z) {
        pos = grow(pos, 3 * posCount + 3);
        pos[3 * posCount] = x;
        pos[3 * posCount + 1] = y;
        pos[3 * posCount + 2] = z;
        posCount++;
    }

    void addNormal(double x, double y, double z) {
        nrm = grow(nrm, 3 * nrmCount + 3);
        nrm[3 * nrmCount] = x;
        nrm[3 * nrmCount + 1] = y;
        nrm[3 * nrmCount + 2] = z;
        nrmCount++;
    }

    void addTriangle(int p0, int n0, int p1, int n1, int p2, int n2, int material, int group) {
        int t = triangleCount();
        cornerPos = grow(cornerPos, cornerCount + 3);
        cornerNrm = grow(cornerNrm, cornerCount + 3);
        triMaterial = grow(triMaterial, t + 1);
        triGroup = grow(triGroup, t + 1);
        cornerPos[cornerCount] = p0;
        cornerNrm[cornerCount++] = n0;
        cornerPos[cornerCount] = p1;
        cornerNrm[cornerCount++] = n1;
        cornerPos[cornerCount] = p2;
        cornerNrm[cornerCount++] = n2;
        triMaterial[t] = material;
        triGroup[t] = group;
    }

    /** The index of a {@code usemtl} name, registered at its first use. */
    int material(String name, int line) {
        return materialIndex.computeIfAbsent(name, n -> {
            materialNames.add(n);
            materialLines.add(line);
            return materialNames.size() - 1;
        });
    }

    /**
     * Turns the mesh so that the given axis points up (+y): a proper rotation (no mirror, so
     * the winding and the handedness of the model stay), applied to positions and normals.
     */
    void standUp(Axis up) {
        rotate(pos, posCount, up);
        rotate(nrm, nrmCount, up);
    }

    private static void rotate(double[] a, int n, Axis up) {
        for (int i = 0; i < 3 * n; i += 3) {
            double x = a[i], y = a[i + 1], z = a[i + 2];
            switch (up) {
                case Y -> { }
                case NEG_Y -> { a[i + 1] = -y; a[i + 2] = -z; }            // half turn about x
                case Z -> { a[i + 1] = z; a[i + 2] = -y; }                 // −90° about x: +z up, −y to the front (+z)
                case NEG_Z -> { a[i + 1] = -z; a[i + 2] = y; }             // +90° about x
                case X -> { a[i] = -y; a[i + 1] = x; }                     // +90° about z
                case NEG_X -> { a[i] = y; a[i + 1] = -x; }                 // −90° about z
            }
        }
    }

    /** The model's up axis in its own coordinates. */
    enum Axis {
        X, Y, Z, NEG_X, NEG_Y, NEG_Z;

        static Axis parse(String s) {
            return switch (s.toLowerCase(java.util.Locale.ROOT)) {
                case "x", "+x" -> X;
                case "y", "+y" -> Y;
                case "z", "+z" -> Z;
                case "-x" -> NEG_X;
                case "-y" -> NEG_Y;
                case "-z" -> NEG_Z;
                default -> throw new IllegalArgumentException("--up takes x, y, z, -x, -y or -z, not '" + s + "'");
            };
        }
    }

    static double[] grow(double[] a, int need) { return need <= a.length ? a : Arrays.copyOf(a, Math.max(need, 2 * a.length)); }

    static int[] grow(int[] a, int need) { return need <= a.length ? a : Arrays.copyOf(a, Math.max(need, 2 * a.length)); }
}
