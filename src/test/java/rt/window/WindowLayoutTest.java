package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static rt.window.ViewWindowTest.onEdt;

import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** Panels below and beside the view make room for themselves (the window grows around them): the view keeps its size. Needs a display. */
class WindowLayoutTest {
    private JFrame frame;

    @AfterEach
    void close() {
        if (frame != null) ViewWindow.onEventThread(frame::dispose);
    }

    @Test
    void panelsBelowAndBesideGrowTheWindowAndLeaveTheViewItsSize() {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        JPanel view = new JPanel();
        WindowLayout[] layout = new WindowLayout[1];
        ViewWindow.onEventThread(() -> {
            frame = new JFrame("layout");
            view.setPreferredSize(new Dimension(200, 150));
            layout[0] = new WindowLayout(frame, view);
            frame.pack();
            frame.setVisible(true);
        });
        Dimension alone = onEdt(() -> frame.getContentPane().getSize());
        JLabel below = new JLabel("below"), beside = new JLabel("beside the picture");
        beside.setPreferredSize(new Dimension(120, 10));
        // one resize at a time, each confirmed before the next (see settle)
        ViewWindow.onEventThread(() -> layout[0].setBelow(below));
        settle(() -> frame.getContentPane().getHeight() > alone.height);
        ViewWindow.onEventThread(() -> layout[0].setBeside(beside));
        settle(() -> frame.getContentPane().getWidth() == alone.width + 120 && view.getSize().equals(new Dimension(200, 150)));
        assertThat(onEdt(() -> frame.getContentPane().getWidth())).isEqualTo(alone.width + 120);
        assertThat(onEdt(() -> view.getSize())).isEqualTo(new Dimension(200, 150));
        assertThat(onEdt(() -> frame.getContentPane().getHeight())).isGreaterThan(alone.height);
        assertThat(onEdt(() -> below.getWidth())).isEqualTo(320);
        ViewWindow.onEventThread(() -> layout[0].setBeside(null));
        settle(() -> frame.getContentPane().getWidth() == alone.width);
        ViewWindow.onEventThread(() -> layout[0].setBelow(null));
        // the content pane can reach its old size a layout pass before the view gives back the
        // panel's rows (seen once: 200×165 for a moment), so wait for both
        settle(() -> frame.getContentPane().getSize().equals(alone) && view.getSize().equals(new Dimension(200, 150)));
        assertThat(onEdt(() -> frame.getContentPane().getSize())).isEqualTo(alone);
        assertThat(onEdt(() -> view.getSize())).isEqualTo(new Dimension(200, 150));
        assertThat(onEdt(() -> layout[0].below() == null && layout[0].beside() == null)).isTrue();
    }

    /**
     * Waits (up to 10 s) for the window to reach a size and keep it for {@link #STEADY_MS}:
     * the X server confirms each resize later, and without a window manager (Xvfb in CI) a
     * late confirmation of an earlier one can undo the latest on the Java side, for good
     * (seen in CI: the window left at the width of the resize before the last two, when both
     * panels were taken away in one go; and here, 2026-12-25: the width back at 200 just
     * after it had reached 320). So the test resizes once at a time, and only once the one
     * before has held, its confirmations in.
     */
    private static void settle(java.util.function.Supplier<Boolean> reached) {
        long end = System.nanoTime() + 10_000_000_000L;
        long heldSince = -1;
        while (System.nanoTime() < end) {
            if (!onEdt(reached)) heldSince = -1;
            else if (heldSince < 0) heldSince = System.nanoTime();
            else if (System.nanoTime() - heldSince >= STEADY_MS * 1_000_000L) break;
            try {
                Thread.sleep(10);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
        ViewWindow.onEventThread(() -> {}); // and the layout that follows
    }

    /** How long a size must hold before the next resize. */
    static final long STEADY_MS = 300;
}
