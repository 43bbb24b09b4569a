package rt.accel;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.IdentityHashMap;
import java.util.List;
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
import rt.scene.Triangles;
import rt.scene.Vertices;

/**
 * The scene's surfaces ready for intersection (RTS-SPEC §4), in flat arrays:
 *
 * <ul>
 *   <li>Spheres, one per placed copy: the affine map from world space to the unit sphere's
 *       space (12 doubles), so a sphere under any non-singular CMT is intersected as the
 *       exact ellipsoid.
 *   <li>Planes, one per placed copy: a world point and the unit world normal (6).
 *   <li>Triangles are shared, not copied: the triangles of one model (one {@link Group})
 *       that share one CMT S (one {@link Triangles}) form a {@link Mesh} in the space of their
 *       raw vertex coordinates, on the scene model's own arrays, stored once however often
 *       the model is placed. Each placement is an
 *       <em>instance</em>: the mesh and its transform to world space (the instancing CMTs
 *       times S) with the inverse, into which rays are taken. A model placed 1000 times
 *       costs one mesh and 1000 transforms.
 *   <li>Materials: k_a, k_d, k_s (3 each) and p, 10 doubles per material: first the scene's
 *       triangle materials in their order (so a mesh uses the scene's material indices
 *       as they are), then those of spheres and planes.
 * </ul>
 *
 * Models that are hidden and never instanced are never visited. The arrays are public or
 * package-private for the hot loops that read them; nothing may write to them.
 */
public final class SceneGeometry {
    public static final int MATERIAL_STRIDE = 10;

    public final double[] sphereToUnit;
    /**
     * Per sphere: world centre and r² when the sphere is round in world space (its CMT a
     * similarity), else r² = 0; lets the intersector reject misses without a transform.
     */
    final double[] sphereBall;
    public final int[] sphereMaterial;
    final int sphereCount;

    public final double[] planes;
    public final int[] planeMaterial;
    final int planeCount;

    public final double[] materials;

    final Mesh[] meshes;
    final int instanceCount;
    final int[] instanceMesh;
    /** Per instance: mesh → world (12) and world → mesh (12); identity instances skip the ray transform. */
    final double[] instanceToWorld, worldToInstance;
    final boolean[] instanceIdentity;
    private final long triangleCount;
    /** Where each primitive came from, or null (the renderer's geometry records none). */
    private final Provenance provenance;
    /** Time this took to make, the meshes' BVHs included. */
    final long buildNanos;

    private SceneGeometry(Builder b, long nanos) {
        buildNanos = nanos;
        sphereToUnit = Arrays.copyOf(b.sph, b.nSph * 12);
        sphereBall = new double[4 * b.nSph];
        for (int i = 0; i < b.nSph; i++) ball(i);
        sphereMaterial = Arrays.copyOf(b.sphMat, b.nSph);
        sphereCount = b.nSph;
        planes = Arrays.copyOf(b.pln, b.nPln * 6);
        planeMaterial = Arrays.copyOf(b.plnMat, b.nPln);
        planeCount = b.nPln;
        materials = Arrays.copyOf(b.mat, b.nMat * MATERIAL_STRIDE);
        meshes = b.meshList.toArray(new Mesh[0]);
        instanceCount = b.nInst;
        instanceMesh = Arrays.copyOf(b.instMesh, b.nInst);
        instanceToWorld = Arrays.copyOf(b.instToWorld, 12 * b.nInst);
        worldToInstance = Arrays.copyOf(b.worldToInst, 12 * b.nInst);
        instanceIdentity = Arrays.copyOf(b.instIdentity, b.nInst);
        long t = 0;
        for (int i = 0; i < instanceCount; i++) t += meshes[instanceMesh[i]].count;
        triangleCount = t;
        provenance = b.provenance;
        if (provenance != null) provenance.geometry = this;
    }

    public static SceneGeometry of(Scene scene) { return of(scene, Intersector.BVH_THRESHOLD); }

    /** With a BVH for every mesh of at least {@code treeAt} triangles (tests and benchmarks choose). */
    public static SceneGeometry of(Scene scene, int treeAt) { return build(scene, treeAt, null); }

    /** The same geometry, also recording where each primitive came from (for explaining pixels). */
    public static SceneGeometry withProvenance(Scene scene) {
        return build(scene, Intersector.BVH_THRESHOLD, new Provenance(scene.materials()));
    }

    private static SceneGeometry build(Scene scene, int treeAt, Provenance provenance) {
        long start = System.nanoTime();
        Builder b = new Builder(scene.vertices(), treeAt, provenance);
        for (Material m : scene.materials()) b.appendMaterial(m);
        b.add(scene.root(), Affine.IDENTITY);
        return new SceneGeometry(b, System.nanoTime() - start);
    }

    /** Where each primitive came from; null unless built {@link #withProvenance}. */
    public Provenance provenance() { return provenance; }

    /** Fills sphereBall for sphere i: round when the world→unit linear part L has L·Lᵀ = s²·I (to 1e-12). */
    private void ball(int i) {
        double[] a = sphereToUnit;
        int o = 12 * i;
        double s2 = (sq(a[o]) + sq(a[o + 1]) + sq(a[o + 2]) + sq(a[o + 4]) + sq(a[o + 5]) + sq(a[o + 6])
                + sq(a[o + 8]) + sq(a[o + 9]) + sq(a[o + 10])) / 3;
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                double dot = a[o + 4 * r] * a[o + 4 * c] + a[o + 4 * r + 1] * a[o + 4 * c + 1] + a[o + 4 * r + 2] * a[o + 4 * c + 2];
                if (!(Math.abs(dot - (r == c ? s2 : 0)) <= 1e-12 * s2)) return; // not round: r² stays 0
            }
        }
        Affine u = Affine.of(Arrays.copyOfRange(a, o, o + 12)).inverse();
        sphereBall[4 * i] = u.get(0, 3);
        sphereBall[4 * i + 1] = u.get(1, 3);
        sphereBall[4 * i + 2] = u.get(2, 3);
        sphereBall[4 * i + 3] = 1 / s2;
    }

    public int sphereCount() { return sphereCount; }
    /** Triangles placed in the scene, counting every instance's copies. */
    public long placedTriangleCount() { return triangleCount; }
    /** Triangles placed in the scene (as {@link #placedTriangleCount()}), for scenes below 2³¹. */
    public int triangleCount() { return (int) Math.min(Integer.MAX_VALUE, triangleCount); }
    /** Triangles stored: each mesh once, however often it is placed. */
    public long storedTriangleCount() {
        long n = 0;
        for (Mesh m : meshes) n += m.count;
        return n;
    }
    public int planeCount() { return planeCount; }
    /** Time making this took, its meshes' BVHs included. */
    public long meshBuildNanos() { return buildNanos; }
    public int meshCount() { return meshes.length; }
    public int instanceCount() { return instanceCount; }
    /** Top-level primitives an acceleration structure can bound: spheres, then mesh instances. */
    public int boundedCount() { return sphereCount + instanceCount; }

    /**
     * Writes the world bounds of top-level primitive {@code id} (spheres first, then
     * instances) into out[at..at+5], rounded outwards to floats.
     */
    void bounds(int id, float[] out, int at) {
        if (id < sphereCount) {
            // unit→world U = (world→unit)⁻¹; the ellipsoid's half extent on axis i is ‖row i of U's linear part‖
            Affine u = Affine.of(Arrays.copyOfRange(sphereToUnit, 12 * id, 12 * id + 12)).inverse();
            for (int i = 0; i < 3; i++) {
                double e = Math.sqrt(sq(u.get(i, 0)) + sq(u.get(i, 1)) + sq(u.get(i, 2)));
                e *= 1 + 1e-12; // cover rounding in the inverse
                BvhTree.putBounds(out, at + i, u.get(i, 3) - e, u.get(i, 3) + e);
            }
            return;
        }
        int inst = id - sphereCount;
        double[] mb = meshes[instanceMesh[inst]].box;
        double[] m = instanceToWorld;
        int o = 12 * inst;
        for (int i = 0; i < 3; i++) {
            // the image of an axis-aligned box: centre ± Σ_j |m_ij|·half_j (Arvo 1990)
            double c = m[o + 4 * i + 3], e = 0;
            for (int j = 0; j < 3; j++) {
                double mij = m[o + 4 * i + j];
                c += mij * 0.5 * (mb[j] + mb[3 + j]);
                e += Math.abs(mij) * 0.5 * (mb[3 + j] - mb[j]);
            }
            double pad = 1e-9 * (Math.abs(c) + e); // rounding of the transform
            BvhTree.putBounds(out, at + i, c - e - pad, c + e + pad);
        }
    }

    /**
     * The world-space normals of triangle {@code tri} of instance {@code inst}, computed as
     * RTS-SPEC §2/§4 state: out[0..2] the unit geometric normal (p_b − p_a) × (p_c − p_a) of
     * the world corners, turned to the side the corner normals point to; out[3..11] the unit
     * world corner normals, normalise(inverse transpose · d/‖d‖), or all zero when the
     * triangle is flat (some corner's d is zero).
     */
    public void triangleNormals(int inst, int tri, double[] out) {
        Mesh mesh = meshes[instanceMesh[inst]];
        double[] v = mesh.positions, m = instanceToWorld, w = worldToInstance;
        int o = 12 * inst;
        int a = mesh.corners[3 * tri], b = mesh.corners[3 * tri + 1], c = mesh.corners[3 * tri + 2];
        // world corners, as Affine.applyToPoint computes them
        double ax = m[o] * v[a] + m[o + 1] * v[a + 1] + m[o + 2] * v[a + 2] + m[o + 3];
        double ay = m[o + 4] * v[a] + m[o + 5] * v[a + 1] + m[o + 6] * v[a + 2] + m[o + 7];
        double az = m[o + 8] * v[a] + m[o + 9] * v[a + 1] + m[o + 10] * v[a + 2] + m[o + 11];
        double bx = m[o] * v[b] + m[o + 1] * v[b + 1] + m[o + 2] * v[b + 2] + m[o + 3] - ax;
        double by = m[o + 4] * v[b] + m[o + 5] * v[b + 1] + m[o + 6] * v[b + 2] + m[o + 7] - ay;
        double bz = m[o + 8] * v[b] + m[o + 9] * v[b + 1] + m[o + 10] * v[b + 2] + m[o + 11] - az;
        double cx = m[o] * v[c] + m[o + 1] * v[c + 1] + m[o + 2] * v[c + 2] + m[o + 3] - ax;
        double cy = m[o + 4] * v[c] + m[o + 5] * v[c + 1] + m[o + 6] * v[c + 2] + m[o + 7] - ay;
        double cz = m[o + 8] * v[c] + m[o + 9] * v[c + 1] + m[o + 10] * v[c + 2] + m[o + 11] - az;
        unit(by * cz - bz * cy, bz * cx - bx * cz, bx * cy - by * cx, out, 0);
        // the corner normals (the vertices' directions), read where the scene keeps them
        double[] n = out;
        mesh.normal(a, n, 3);
        mesh.normal(b, n, 6);
        mesh.normal(c, n, 9);
        boolean curved = !zero(n, 3) && !zero(n, 6) && !zero(n, 9);
        if (!curved) {
            Arrays.fill(out, 3, 12, 0);
        } else {
            worldNormal(n, 3, w, o, out, 3);
            worldNormal(n, 6, w, o, out, 6);
            worldNormal(n, 9, w, o, out, 9);
            double sx = out[3] + out[6] + out[9], sy = out[4] + out[7] + out[10], sz = out[5] + out[8] + out[11];
            if (out[0] * sx + out[1] * sy + out[2] * sz < 0) {
                out[0] = -out[0];
                out[1] = -out[1];
                out[2] = -out[2];
            }
        }
    }

    /**
     * The world corners a, b, c of triangle {@code tri} of instance {@code inst} into
     * out[at..at+8], as {@link #triangleNormals} computes them (Affine.applyToPoint's order).
     */
    public void triangleCorners(int inst, int tri, double[] out, int at) {
        Mesh mesh = meshes[instanceMesh[inst]];
        double[] v = mesh.positions, m = instanceToWorld;
        int o = 12 * inst;
        for (int k = 0; k < 3; k++, at += 3) {
            int p = mesh.corners[3 * tri + k];
            out[at] = m[o] * v[p] + m[o + 1] * v[p + 1] + m[o + 2] * v[p + 2] + m[o + 3];
            out[at + 1] = m[o + 4] * v[p] + m[o + 5] * v[p + 1] + m[o + 6] * v[p + 2] + m[o + 7];
            out[at + 2] = m[o + 8] * v[p] + m[o + 9] * v[p + 1] + m[o + 10] * v[p + 2] + m[o + 11];
        }
    }

    private static boolean zero(double[] n, int at) { return n[at] == 0 && n[at + 1] == 0 && n[at + 2] == 0; }

    /** normalise(Lᵀ · normalise(d)) with L the linear part of world→mesh: the inverse transpose of mesh→world. */
    private static void worldNormal(double[] n, int at, double[] w, int o, double[] out, int to) {
        unit(n[at], n[at + 1], n[at + 2], out, to);
        double dx = out[to], dy = out[to + 1], dz = out[to + 2];
        unit(w[o] * dx + w[o + 4] * dy + w[o + 8] * dz, w[o + 1] * dx + w[o + 5] * dy + w[o + 9] * dz,
                w[o + 2] * dx + w[o + 6] * dy + w[o + 10] * dz, out, to);
    }

    /**
     * (x, y, z) scaled to unit length into out[at..at+2]; the zero vector stays zero.
     * Components whose squares under- or overflow (1e-200, 1e200) are first divided by the
     * largest, as {@link Vec3#normalized} does, so such a direction is still a direction.
     */
    private static void unit(double x, double y, double z, double[] out, int at) {
        double len = Math.sqrt(x * x + y * y + z * z);
        if (!(len > 0x1p-500 && len < 0x1p500)) {
            double s = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
            if (s > 0 && Double.isFinite(s)) {
                x /= s;
                y /= s;
                z /= s;
                len = Math.sqrt(x * x + y * y + z * z);
            }
        }
        double inv = len == 0 ? 0 : 1 / len;
        out[at] = x * inv;
        out[at + 1] = y * inv;
        out[at + 2] = z * inv;
    }

    /** The material index of triangle {@code tri} of instance {@code inst}. */
    public int triangleMaterial(int inst, int tri) {
        Mesh mesh = meshes[instanceMesh[inst]];
        return mesh.source.material(mesh.original(tri));
    }

    /** The input line of triangle {@code tri} of instance {@code inst} (a hit's {@link Hit#index}). */
    public int triangleLine(int inst, int tri) {
        Mesh mesh = meshes[instanceMesh[inst]];
        return mesh.source.line(mesh.original(tri));
    }

    /**
     * The world corners of every placed triangle, 9 doubles each, instance by instance and
     * in input order within each: a fresh array for tests and tools (the renderer never makes one).
     */
    public double[] worldTriangleCorners() {
        double[] out = new double[9 * triangleCount()];
        int k = 0;
        for (int inst = 0; inst < instanceCount; inst++) {
            Mesh mesh = meshes[instanceMesh[inst]];
            Affine m = Affine.of(Arrays.copyOfRange(instanceToWorld, 12 * inst, 12 * inst + 12));
            for (int t = 0; t < mesh.count; t++) {
                for (int c = 0; c < 3; c++) {
                    Vec3 p = m.applyToPoint(mesh.vertices.position(mesh.source.corner(t, c)));
                    out[k++] = p.x();
                    out[k++] = p.y();
                    out[k++] = p.z();
                }
            }
        }
        return out;
    }

    private static double sq(double v) { return v * v; }

    private static final class Builder {
        final Vertices v;
        double[] sph = new double[12 * 4], pln = new double[6 * 2], mat = new double[MATERIAL_STRIDE * 4];
        int[] sphMat = new int[4], plnMat = new int[2];
        int nSph, nPln, nMat;
        final Map<Material, Integer> materialIndex = new IdentityHashMap<>();
        final List<Mesh> meshList = new ArrayList<>();
        /** Per model: its meshes, one per distinct surface CMT, built when the model is first placed. */
        final Map<Group, Map<Affine, Integer>> meshesOf = new IdentityHashMap<>();
        /** Meshes of at least this many triangles get a BVH. */
        final int treeAt;
        /** Scene vertex → mesh vertex while a mesh is made (see {@link Mesh}). */
        int[] vertexScratch;
        int[] instMesh = new int[4];
        double[] instToWorld = new double[48], worldToInst = new double[48];
        boolean[] instIdentity = new boolean[4];
        int nInst;
        final Provenance provenance;
        /** With provenance: the instances that place the group being added, innermost first. */
        Provenance.Chain chain;

        Builder(Vertices v, int treeAt, Provenance provenance) {
            this.v = v;
            this.treeAt = treeAt;
            this.provenance = provenance;
        }

        void add(Group g, Affine parent) {
            boolean top = parent.isIdentity();
            Affine lastS = null, lastWorld = null;
            for (Surface s : g.surfaces()) {
                // consecutive surfaces mostly share one CMT object: compose it once
                if (s.transform() != lastS) {
                    lastS = s.transform();
                    lastWorld = top ? lastS : parent.times(lastS);
                }
                if (s instanceof Sphere sp) sphere(sp, lastWorld);
                else if (s instanceof Plane pl) plane(pl, lastWorld);
            }
            for (Map.Entry<Affine, Integer> e : meshes(g).entrySet()) {
                Affine s = e.getKey();
                instance(e.getValue(), top ? s : parent.times(s));
            }
            for (Instance i : g.instances()) {
                Provenance.Chain outer = chain;
                if (provenance != null) chain = new Provenance.Chain(i, outer);
                add(i.model(), top ? i.transform() : parent.times(i.transform()));
                chain = outer;
            }
        }

        /** The meshes of model g, one per {@link Triangles} (per CMT), built when g is first placed. */
        Map<Affine, Integer> meshes(Group g) {
            Map<Affine, Integer> known = meshesOf.get(g);
            if (known != null) return known;
            Map<Affine, Integer> result = new java.util.LinkedHashMap<>();
            for (Triangles t : g.triangles()) {
                result.put(t.transform(), meshList.size());
                if (vertexScratch == null) {
                    vertexScratch = new int[v.count()];
                    Arrays.fill(vertexScratch, -1);
                }
                meshList.add(new Mesh(v, t, treeAt, vertexScratch));
            }
            meshesOf.put(g, result);
            return result;
        }

        void instance(int mesh, Affine toWorld) {
            if (toWorld.isSingular()) return; // flattened to nothing visible
            if (instMesh.length == nInst) {
                int cap = 2 * nInst;
                instMesh = Arrays.copyOf(instMesh, cap);
                instToWorld = Arrays.copyOf(instToWorld, 12 * cap);
                worldToInst = Arrays.copyOf(worldToInst, 12 * cap);
                instIdentity = Arrays.copyOf(instIdentity, cap);
            }
            boolean identity = toWorld.isIdentity();
            toWorld.copyInto(instToWorld, 12 * nInst);
            (identity ? toWorld : toWorld.inverse()).copyInto(worldToInst, 12 * nInst);
            instIdentity[nInst] = identity;
            instMesh[nInst++] = mesh;
            if (provenance != null) provenance.instanceChains.add(chain);
        }

        int material(Material m) {
            Integer known = materialIndex.get(m);
            return known != null ? known : appendMaterial(m);
        }

        /** Adds m as the next material, whether or not it is already there (the scene's materials keep their indices). */
        int appendMaterial(Material m) {
            if (mat.length < (nMat + 1) * MATERIAL_STRIDE) mat = Arrays.copyOf(mat, mat.length * 2);
            int o = nMat * MATERIAL_STRIDE;
            put(mat, o, m.ambient());
            put(mat, o + 3, m.diffuse());
            put(mat, o + 6, m.specular());
            mat[o + 9] = m.exponent();
            materialIndex.putIfAbsent(m, nMat);
            return nMat++;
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
            if (provenance != null) {
                provenance.spheres.add(s);
                provenance.sphereChains.add(chain);
            }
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
            if (provenance != null) {
                provenance.planes.add(p);
                provenance.planeChains.add(chain);
            }
        }

        static void put(double[] a, int o, Vec3 p) {
            a[o] = p.x();
            a[o + 1] = p.y();
            a[o + 2] = p.z();
        }
    }
}
