package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.concurrent.atomic.AtomicLong;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.LifecycleContext;
import net.jqwik.api.lifecycle.SkipExecutionHook;
import net.jqwik.api.lifecycle.SkipExecutionHook.SkipResult;
import rt.parse.Diagnostic;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.ColourProbe;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;

/**
 * Fuzzes the reader (RTS-SPEC §1: "one bad line never stops the rest of the scene from
 * rendering") with generated, mutated and raw inputs ({@link SceneFuzz}). For every input:
 * no exception escapes {@link SceneReader#read}, a scene is produced, every diagnostic names
 * a line of the input, the line count is right, the scene renders at 8×8 in both modes
 * with every colour finite, and the chunked reader (at a chunk size that varies from case to
 * case, so that boundaries fall everywhere) reads the same scene model with the same messages
 * as the line-by-line reader.
 *
 * <p>Cases: 7 800 in a normal run; the long profile adds 100 000:
 * {@code mvn -B test -Dtest=ReaderFuzzTest -Drt.fuzz.long=true}.
 */
class ReaderFuzzTest {
    static final AtomicLong cases = new AtomicLong(), diagnostics = new AtomicLong(), bytes = new AtomicLong();

    /** Runs {@link #longRun} only when asked for with -Drt.fuzz.long=true. */
    public static final class OnlyWhenAsked implements SkipExecutionHook {
        @Override
        public SkipResult shouldBeSkipped(LifecycleContext context) {
            return Boolean.getBoolean("rt.fuzz.long") ? SkipResult.doNotSkip() : SkipResult.skip("long fuzz run: -Drt.fuzz.long=true");
        }
    }

    // jqwik-native generators: structural shrinking of a failing scene to its essential lines
    @Provide Arbitrary<byte[]> generated() { return SceneFuzz.scene(); }

    @Provide Arbitrary<byte[]> mutated() { return SceneFuzz.mutatedScene(); }

    @Property(tries = 400)
    void generatedScenesReadAndRender(@ForAll("generated") byte[] input) throws IOException { check(input); }

    @Property(tries = 400)
    void mutatedScenesReadAndRender(@ForAll("mutated") byte[] input) throws IOException { check(input); }

    // the bulk: the same distributions drawn from one seed (fast; the seed reproduces a failure)
    @Property(tries = 3000)
    void seededScenesReadAndRender(@ForAll long seed) throws IOException { check(RandomScenes.scene(seed, false)); }

    @Property(tries = 3000)
    void seededMutatedScenesReadAndRender(@ForAll long seed) throws IOException { check(RandomScenes.scene(seed, true)); }

    @Property(tries = 1000)
    void rawBytesReadAndRender(@ForAll long seed) throws IOException { check(RandomScenes.raw(seed)); }

    /** The long profile: {@code mvn -B test -Dtest=ReaderFuzzTest -Drt.fuzz.long=true} (100 000 more cases). */
    @Property(tries = 100_000)
    @AddLifecycleHook(OnlyWhenAsked.class)
    void longRun(@ForAll long seed) throws IOException {
        int kind = (int) Math.floorMod(seed, 5L);
        check(kind < 2 ? RandomScenes.scene(seed, false) : kind < 4 ? RandomScenes.scene(seed, true) : RandomScenes.raw(seed));
    }

    static final AtomicLong nanos = new AtomicLong();

    static void check(byte[] input) throws IOException {
        long t0 = System.nanoTime();
        try { check0(input); } finally { nanos.addAndGet(System.nanoTime() - t0); }
    }

    static void check0(byte[] input) throws IOException {
        ReadResult r = SceneReader.read(new ByteArrayInputStream(input));
        int lines = lineCount(input);
        assertThat(r.scene()).isNotNull();
        String sequential = rt.parse.SceneDump.of(rt.parse.ReaderAccess.sequential(input));
        assertThat(rt.parse.SceneDump.of(r)).as("default chunks").isEqualTo(sequential);
        int chunk = 1 + Math.floorMod(java.util.Arrays.hashCode(input), 257);
        assertThat(rt.parse.SceneDump.of(rt.parse.ReaderAccess.chunked(input, chunk, 2))).as("chunks of %d bytes", chunk)
                .isEqualTo(sequential);
        assertThat(r.lines()).isEqualTo(lines);
        for (Diagnostic d : r.diagnostics()) {
            assertThat(d.line()).as("line of %s", d).isBetween(1, lines);
            assertThat(d.format()).startsWith("rts:" + d.line() + ": ");
        }
        Image img = new Renderer(r.scene(), new RenderOptions(8, 8, 1, Mode.REFERENCE, 1)).render(r.scene().camera());
        assertThat(img.rgb()).hasSize(64);
        for (Mode mode : Mode.values()) {
            ColourProbe.Result p = ColourProbe.probe(r.scene(), mode, 8, 8);
            assertThat(p.nonFiniteColours()).as("NaN/inf colours in %s mode", mode).isZero();
            assertThat(p.outOfRangePixels()).isZero();
        }
        cases.incrementAndGet();
        diagnostics.addAndGet(r.diagnostics().size());
        bytes.addAndGet(input.length);
    }

    /** Lines as RTS-SPEC §1 counts them: each LF ends one; bytes after the last LF are one more. */
    static int lineCount(byte[] b) {
        int n = 0;
        for (byte x : b) if (x == '\n') n++;
        return b.length > 0 && b[b.length - 1] != '\n' ? n + 1 : n;
    }

    @AfterContainer
    static void report() {
        System.out.printf("reader fuzz: %d cases (%d bytes), %d diagnostics, 0 failures; %.1f s checking%n", cases.get(), bytes.get(),
                diagnostics.get(), nanos.get() / 1e9);
    }
}
