package rt.math;

/** An immutable 3-vector for the scene model and set-up code; hot loops use flat arrays instead. */
public record Vec3(double x, double y, double z) {
    public static final Vec3 ZERO = new Vec3(0, 0, 0);

    public Vec3 plus(Vec3 o) { return new Vec3(x + o.x, y + o.y, z + o.z); }
    public Vec3 minus(Vec3 o) { return new Vec3(x - o.x, y - o.y, z - o.z); }
    public Vec3 times(double s) { return new Vec3(x * s, y * s, z * s); }
    public double dot(Vec3 o) { return x * o.x + y * o.y + z * o.z; }

    public Vec3 cross(Vec3 o) {
        return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
    }

    public double length() { return Math.sqrt(dot(this)); }

    public boolean isZero() { return x == 0 && y == 0 && z == 0; }

    /**
     * This vector scaled to unit length; the zero vector stays zero. When the squares would
     * underflow or overflow (components beyond 2^±500), it is divided by its largest
     * component first, as hypot does: a direction written as 1e-200 or 1e200 is still a
     * direction.
     */
    public Vec3 normalized() {
        double len = length();
        if (len > 0x1p-500 && len < 0x1p500) return times(1 / len);
        double m = maxAbs();
        if (m == 0 || !Double.isFinite(m)) return m == 0 ? this : times(1 / len);
        Vec3 s = new Vec3(x / m, y / m, z / m);
        return s.times(1 / s.length());
    }

    /** Component-wise ==, so −0.0 equals 0.0 (a record's default equals would tell them apart). */
    @Override
    public boolean equals(Object o) {
        return o instanceof Vec3 v && x == v.x && y == v.y && z == v.z;
    }

    @Override
    public int hashCode() {
        return java.util.Objects.hash(x + 0.0, y + 0.0, z + 0.0);
    }

    public double maxAbs() { return Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z))); }
}
