package rt.accel;

import java.util.Arrays;
import java.util.IdentityHashMap;
import java.util.Map;
import rt.math.Affine;
import rt.math.Vec3;
import rt.scene.Group;
import rt.scene.Instance;
import rt.scene.Material;
import rt.scene.Plane;
import rt.scene.Scene;
import rt.scene.Sphere;
import rt.scene.Surface;
import rt.scene.Triangle;
import rt.scene.Vertices;

/**
 * The scene's surfaces in world space, in flat arrays, ready for intersection: every
 * instance expanded, every CMT applied (RTS-SPEC §4).
 *
 * <ul>
 *   <li>Spheres: the affine map from world space to the unit sphere's space (12 doubles), so
 *       a sphere under any non-singular CMT is intersected as the exact ellipsoid.
 *   <li>Triangles: world corners (9), world unit corner normals (9, all zero for a flat
 *       triangle) and the unit geometric normal oriented to the corner normals' side (3).
 *   <li>Planes: a world point and the unit world normal (6).
 *   <li>Materials: k_a, k_d, k_s (3 each) and p, 10 doubles per material.
 * </ul>
 *
 * The arrays are public for the hot loops that read them; nothing may write to them.
 */
public final class SceneGeometry {
    public static final int MATERIAL_STRIDE = 10;

    public final double[] sphereToUnit;
    public final int[] sphereMaterial;
    final int sphereCount;

    public final double[] triangleCorners;
    public final double[] triangleNormals;
    public final double[] triangleFacet;
    public final int[] triangleMaterial;
    final int triangleCount;

    public final double[] planes;
    public final int[] planeMaterial;
    final int planeCount;

    public final double[] materials;

    private SceneGeometry(Builder b) {
        sphereToUnit = Arrays.copyOf(b.sph, b.nSph * 12);
        sphereMaterial = Arrays.copyOf(b.sphMat, b.nSph);
        sphereCount = b.nSph;
        triangleCorners = Arrays.copyOf(b.tri, b.nTri * 9);
        triangleNormals = Arrays.copyOf(b.triN, b.nTri * 9);
        triangleFacet = Arrays.copyOf(b.triG, b.nTri * 3);
        triangleMaterial = Arrays.copyOf(b.triMat, b.nTri);
        triangleCount = b.nTri;
        planes = Arrays.copyOf(b.pln, b.nPln * 6);
        planeMaterial = Arrays.copyOf(b.plnMat, b.nPln);
        planeCount = b.nPln;
        materials = Arrays.copyOf(b.mat, b.nMat * MATERIAL_STRIDE);
    }

    public static SceneGeometry of(Scene scene) {
        Builder b = new Builder(scene.vertices());
        b.add(scene.root(), Affine.IDENTITY);
        return new SceneGeometry(b);
    }

    public int sphereCount() { return sphereCount; }
    public int triangleCount() { return triangleCount; }
    public int planeCount() { return planeCount; }
    /** Spheres and triangles: the primitives an acceleration structure can bound. */
    public int boundedCount() { return sphereCount + triangleCount; }

    /** Writes the world bounds of bounded primitive {@code id} (spheres first) into out[at..at+5]. */
    void bounds(int id, double[] out, int at) {
        if (id < sphereCount) {
            // unit→world U = (world→unit)⁻¹; the ellipsoid's half extent on axis i is ‖row i of U's linear part‖
            Affine u = Affine.of(Arrays.copyOfRange(sphereToUnit, 12 * id, 12 * id + 12)).inverse();
            for (int i = 0; i < 3; i++) {
                double e = Math.sqrt(sq(u.get(i, 0)) + sq(u.get(i, 1)) + sq(u.get(i, 2)));
                e *= 1 + 1e-12; // cover rounding in the inverse
                out[at + i] = u.get(i, 3) - e;
                out[at + 3 + i] = u.get(i, 3) + e;
            }
        } else {
            int t = 9 * (id - sphereCount);
            for (int i = 0; i < 3; i++) {
                double a = triangleCorners[t + i], b = triangleCorners[t + 3 + i], c = triangleCorners[t + 6 + i];
                out[at + i] = Math.min(a, Math.min(b, c));
                out[at + 3 + i] = Math.max(a, Math.max(b, c));
            }
        }
    }

    private static double sq(double v) { return v * v; }

    private static final class Builder {
        final Vertices v;
        double[] sph = new double[12 * 4], tri = new double[9 * 16], triN = new double[9 * 16], triG = new double[3 * 16];
        double[] pln = new double[6 * 2], mat = new double[MATERIAL_STRIDE * 4];
        int[] sphMat = new int[4], triMat = new int[16], plnMat = new int[2];
        int nSph, nTri, nPln, nMat;
        final Map<Material, Integer> materialIndex = new IdentityHashMap<>();

        Builder(Vertices v) { this.v = v; }

        void add(Group g, Affine parent) {
            boolean top = parent.isIdentity();
            for (Surface s : g.surfaces()) add(s, top ? s.transform() : parent.times(s.transform()));
            for (Instance i : g.instances()) add(i.model(), top ? i.transform() : parent.times(i.transform()));
        }

        int material(Material m) {
            Integer known = materialIndex.get(m);
            if (known != null) return known;
            if (mat.length < (nMat + 1) * MATERIAL_STRIDE) mat = Arrays.copyOf(mat, mat.length * 2);
            int o = nMat * MATERIAL_STRIDE;
            put(mat, o, m.ambient());
            put(mat, o + 3, m.diffuse());
            put(mat, o + 6, m.specular());
            mat[o + 9] = m.exponent();
            materialIndex.put(m, nMat);
            return nMat++;
        }

        void add(Surface s, Affine m) {
            if (s instanceof Sphere sp) sphere(sp, m);
            else if (s instanceof Plane pl) plane(pl, m);
            else if (s instanceof Triangle t) triangle(t, m);
        }

        void sphere(Sphere s, Affine m) {
            Vec3 c = v.position(s.vertex());
            double r = v.direction(s.vertex()).length();
            Affine unitToWorld = m.times(Affine.translation(c.x(), c.y(), c.z())).times(Affine.scale(r, r, r));
            if (unitToWorld.isSingular()) return; // a radius far below the CMT's scale: nothing to see
            if (sph.length < (nSph + 1) * 12) {
                sph = Arrays.copyOf(sph, sph.length * 2);
                sphMat = Arrays.copyOf(sphMat, sphMat.length * 2);
            }
            unitToWorld.inverse().copyInto(sph, 12 * nSph);
            sphMat[nSph++] = material(s.material());
        }

        void plane(Plane p, Affine m) {
            Vec3 n = m.inverse().applyTransposeToVector(v.direction(p.vertex()).normalized()).normalized();
            Vec3 q = m.applyToPoint(v.position(p.vertex()));
            if (n.isZero() || !Double.isFinite(n.x() + n.y() + n.z())) return;
            if (pln.length < (nPln + 1) * 6) {
                pln = Arrays.copyOf(pln, pln.length * 2);
                plnMat = Arrays.copyOf(plnMat, plnMat.length * 2);
            }
            put(pln, 6 * nPln, q);
            put(pln, 6 * nPln + 3, n);
            plnMat[nPln++] = material(p.material());
        }

        void triangle(Triangle t, Affine m) {
            Vec3 a = m.applyToPoint(v.position(t.a())), b = m.applyToPoint(v.position(t.b())),
                    c = m.applyToPoint(v.position(t.c()));
            Vec3 facet = b.minus(a).cross(c.minus(a)).normalized();
            if (facet.isZero() || !Double.isFinite(facet.x() + facet.y() + facet.z())) return;
            Vec3 da = v.direction(t.a()), db = v.direction(t.b()), dc = v.direction(t.c());
            boolean curved = !da.isZero() && !db.isZero() && !dc.isZero();
            Vec3 na = Vec3.ZERO, nb = Vec3.ZERO, nc = Vec3.ZERO;
            if (curved) {
                Affine inv = m.isIdentity() ? m : m.inverse();
                na = inv.applyTransposeToVector(da.normalized()).normalized();
                nb = inv.applyTransposeToVector(db.normalized()).normalized();
                nc = inv.applyTransposeToVector(dc.normalized()).normalized();
                // the facet faces the side its corner normals point to (a mirroring CMT reverses the winding)
                if (facet.dot(na.plus(nb).plus(nc)) < 0) facet = facet.times(-1);
            }
            if (tri.length < (nTri + 1) * 9) {
                int cap = tri.length / 9 * 2;
                tri = Arrays.copyOf(tri, cap * 9);
                triN = Arrays.copyOf(triN, cap * 9);
                triG = Arrays.copyOf(triG, cap * 3);
                triMat = Arrays.copyOf(triMat, cap);
            }
            int o = 9 * nTri;
            put(tri, o, a);
            put(tri, o + 3, b);
            put(tri, o + 6, c);
            put(triN, o, na);
            put(triN, o + 3, nb);
            put(triN, o + 6, nc);
            put(triG, 3 * nTri, facet);
            triMat[nTri++] = material(t.material());
        }

        static void put(double[] a, int o, Vec3 p) {
            a[o] = p.x();
            a[o + 1] = p.y();
            a[o + 2] = p.z();
        }
    }
}
