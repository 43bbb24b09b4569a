package rt.window;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Toolkit;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import javax.swing.JComponent;
import rt.output.PngWriter;
import rt.window.ProgressiveRenderer.Frame;

/**
 * Shows the latest frame, scaled to the component with nearest-neighbour blocks (so a
 * coarse stage looks like large pixels). Touched on the event dispatch thread only.
 */
final class ViewPanel extends JComponent {
    /** Told, after the paint, that a frame reached the screen, with {@link System#nanoTime()} then. */
    interface ShownListener {
        void shown(Frame frame, long shownNanos);
    }

    private final List<ShownListener> listeners = new CopyOnWriteArrayList<>();
    private Frame frame;
    private BufferedImage image;
    private boolean reported;
    /** The pixel being explained, ringed on the picture; x = −1: none. */
    private int markX = -1, markY;

    ViewPanel(int width, int height) {
        setPreferredSize(new Dimension(width, height));
        setOpaque(true);
        setFocusable(true);
    }

    void addShownListener(ShownListener l) { listeners.add(l); }

    Frame frame() { return frame; }

    /**
     * Replaces the picture, painting it at once: the caller has just checked that the frame
     * is of the latest view, and a later paint could come after a newer request. Frames of an
     * older view than the one shown are dropped.
     */
    void show(Frame f) {
        if (frame != null && f.generation() < frame.generation()) return;
        frame = f;
        image = PngWriter.toBufferedImage(f.image());
        reported = false;
        if (isShowing()) paintImmediately(0, 0, getWidth(), getHeight());
        else repaint();
    }

    /** Rings pixel (x, y) of the view (the one explained beside it); x = −1: no ring. */
    void mark(int x, int y) {
        markX = x;
        markY = y;
        repaint();
    }

    @Override
    protected void paintComponent(Graphics g) {
        draw((Graphics2D) g);
        if (image != null && !reported) {
            Toolkit.getDefaultToolkit().sync();
            reported = true;
            long now = System.nanoTime();
            for (ShownListener l : listeners) l.shown(frame, now);
        }
    }

    private void draw(Graphics2D g) {
        g.setColor(java.awt.Color.BLACK);
        g.fillRect(0, 0, getWidth(), getHeight());
        if (image == null) return;
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
        g.drawImage(image, 0, 0, frame.width(), frame.height(), null);
        if (markX >= 0) { // a ring in two colours, visible on any picture, the pixel itself left uncovered
            g.setColor(java.awt.Color.BLACK);
            g.drawOval(markX - 7, markY - 7, 14, 14);
            g.setColor(java.awt.Color.YELLOW);
            g.drawOval(markX - 6, markY - 6, 12, 12);
        }
    }

    /** What the panel shows now, painted into an image of its size (for tests and the screenshot). */
    BufferedImage snapshot() {
        BufferedImage out = new BufferedImage(Math.max(1, getWidth()), Math.max(1, getHeight()), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        try {
            draw(g);
        } finally {
            g.dispose();
        }
        return out;
    }
}
