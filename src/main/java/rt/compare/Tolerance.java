package rt.compare;

/**
 * When a pair counts as equal: at most {@code percent} % of its pixels may have a channel more
 * than {@code levels} levels (of 255) away from the expected image. The default, 1 level on
 * every pixel, allows for the rounding of one last bit in a colour.
 */
public record Tolerance(int levels, double percent) {
    public static final Tolerance DEFAULT = new Tolerance(1, 0);

    public Tolerance {
        if (levels < 0 || levels > 255) throw new IllegalArgumentException("--max must be a level from 0 to 255");
        if (!(percent >= 0 && percent <= 100)) throw new IllegalArgumentException("--frac must be a percentage from 0 to 100");
    }

    /** True when {@code d} (measured with this tolerance's threshold) is within it. */
    public boolean allows(Difference d) { return d.over() * 100.0 <= percent * d.pixels(); }

    /** {@code at most 0.1 % of pixels more than 1 level off}. */
    public String describe() {
        return (percent == 0 ? "no pixel" : "at most " + Figures.percent(percent) + " % of pixels") + " more than " + levels
                + (levels == 1 ? " level" : " levels") + " off";
    }
}
