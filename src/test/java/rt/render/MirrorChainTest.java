package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/**
 * The arithmetic of {@link MirrorChain} against chains written out by hand: its colour is
 * the recursion c_k = clamp01(L_k + K_k·c_{k+1}), bit for bit, and its bounds after any
 * prefix of a chain contain the colour of the whole chain, so a stop they allow changes no
 * byte.
 */
class MirrorChainTest {
    /** A random chain of n levels: L per channel in [0, 0.3] (a quarter exactly 0), K from a few typical and random values. */
    static double[][] randomChain(SplittableRandom r, int n) {
        double[][] levels = new double[n][6];
        double[] ks = {0, 0.25, 0.5, 0.9, 0.97, 1, r.nextDouble()};
        for (double[] l : levels) {
            for (int c = 0; c < 3; c++) {
                l[c] = r.nextInt(4) == 0 ? 0 : r.nextDouble(0, 0.3) * r.nextDouble();
                l[3 + c] = r.nextInt(3) == 0 ? ks[r.nextInt(ks.length)] : 1 - r.nextDouble() * r.nextDouble() * 0.2;
            }
        }
        return levels;
    }

    /** The recursion as RTS-SPEC §3 writes it, for chain[from..): black beyond the last level. */
    static double recursion(double[][] chain, int from, int c) {
        if (from == chain.length) return 0;
        double v = chain[from][c];
        if (from < chain.length - 1) v += chain[from][3 + c] * recursion(chain, from + 1, c);
        return v > 1 ? 1 : v > 0 ? v : 0;
    }

    static MirrorChain of(double[][] chain, int levels) {
        MirrorChain m = new MirrorChain();
        m.clear();
        for (int k = 0; k < levels; k++) {
            double[] l = chain[k];
            m.add(l[0], l[1], l[2], l[3], l[4], l[5]);
        }
        return m;
    }

    @Test
    void colourIsTheRecursionBitForBit() {
        SplittableRandom r = new SplittableRandom(1);
        double[] out = new double[3];
        for (int i = 0; i < 2000; i++) {
            double[][] chain = randomChain(r, 1 + r.nextInt(40));
            assertThat(of(chain, chain.length).colour(out)).isZero();
            for (int c = 0; c < 3; c++) assertThat(out[c]).isEqualTo(recursion(chain, 0, c));
        }
    }

    @Test
    void boundsAfterAnyPrefixContainTheWholeChain() {
        SplittableRandom r = new SplittableRandom(2);
        double[] out = new double[3];
        long checked = 0, open = 0;
        for (int i = 0; i < 3000; i++) {
            double[][] chain = randomChain(r, 2 + r.nextInt(60));
            double[] whole = new double[3];
            for (int c = 0; c < 3; c++) whole[c] = recursion(chain, 0, c);
            double[] lastSpread = {1, 1, 1};
            MirrorChain m = new MirrorChain();
            m.clear();
            for (int k = 0; k < chain.length; k++) {
                double[] l = chain[k];
                m.add(l[0], l[1], l[2], l[3], l[4], l[5]);
                m.settled(0, false); // composes the bounds
                m.colour(out); // the prefix with the rest black
                for (int c = 0; c < 3; c++) {
                    double spread = m.spread(c);
                    assertThat(whole[c]).as("chain %d, prefix %d, channel %d", i, k + 1, c)
                            .isBetween(out[c] - 1e-12, out[c] + spread + 1e-12);
                    assertThat(spread).isLessThanOrEqualTo(lastSpread[c] + 1e-15);
                    lastSpread[c] = spread;
                    if (spread > 0) open++;
                    checked++;
                }
            }
        }
        assertThat(open).as("bounds that were not yet exact").isGreaterThan(checked / 4);
    }

    @Test
    void theByteRuleStopsOnlyWhereTheByteIsKnown() {
        SplittableRandom r = new SplittableRandom(3);
        double[] out = new double[3];
        int early = 0;
        for (int i = 0; i < 5000; i++) {
            double[][] chain = randomChain(r, 2 + r.nextInt(80));
            MirrorChain m = new MirrorChain();
            m.clear();
            for (int k = 0; k < chain.length - 1; k++) {
                double[] l = chain[k];
                m.add(l[0], l[1], l[2], l[3], l[4], l[5]);
                if (!m.settled(MirrorChain.RESOLUTION, true)) continue;
                m.colour(out);
                for (int c = 0; c < 3; c++) {
                    assertThat(Image.level(out[c])).as("chain %d stopped after %d levels", i, k + 1)
                            .isEqualTo(Image.level(recursion(chain, 0, c)));
                }
                early++;
                break;
            }
        }
        assertThat(early).as("chains the byte rule stopped early").isGreaterThan(1000);
    }

    @Test
    void aBlackPerfectMirrorNeverSettlesAndAWhiteOneAtOnce() {
        MirrorChain m = new MirrorChain();
        m.clear();
        for (int k = 0; k < 1000; k++) {
            m.add(0, 0, 0, 1, 1, 1);
            assertThat(m.settled(MirrorChain.RESOLUTION, true)).isFalse();
        }
        m.clear();
        m.add(1.5, 1, 2, 1, 1, 1); // saturated: whatever follows, the colour is 1
        assertThat(m.settled(0, false)).isTrue();
        assertThat(m.spread(0)).isZero();
    }
}
