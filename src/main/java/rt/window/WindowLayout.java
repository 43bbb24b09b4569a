package rt.window;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Frame;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JPanel;

/**
 * The window's layout: the view in the middle, a panel below it (the messages) and a place
 * beside it, on the right, for a panel about the picture (the explanation of a clicked pixel
 * of issue 11 belongs there). Each is there only while it has something to show.
 *
 * <p>Showing or hiding one grows or shrinks the window around the view rather than taking room
 * from it: the picture is rendered at the view's size, so a panel that squeezed the view would
 * re-render it at another size, and a pixel someone has just pointed at would move. A
 * maximised window cannot grow; there the view gives up the room.
 */
final class WindowLayout {
    private final JFrame frame;
    private final JComponent view;
    private final JPanel content = new JPanel(new BorderLayout());
    private JComponent below, beside;

    WindowLayout(JFrame frame, JComponent view) {
        this.frame = frame;
        this.view = view;
        content.add(view, BorderLayout.CENTER);
        frame.setContentPane(content);
    }

    /** Puts {@code c} below the view (null: nothing); call again after its content changed size. */
    void setBelow(JComponent c) {
        below = place(BorderLayout.SOUTH, below, c);
    }

    /** Puts {@code c} beside the view, on the right (null: nothing). */
    void setBeside(JComponent c) {
        beside = place(BorderLayout.EAST, beside, c);
    }

    JComponent below() { return below; }

    JComponent beside() { return beside; }

    private JComponent place(String where, JComponent old, JComponent c) {
        if (old == null && c == null) return null;
        Dimension keep = view.getSize();
        if (old != null && old != c) content.remove(old);
        if (c != null && old != c) content.add(c, where);
        boolean maximised = (frame.getExtendedState() & Frame.MAXIMIZED_BOTH) != 0;
        if (frame.isDisplayable() && !maximised && keep.width > 0 && keep.height > 0) {
            view.setPreferredSize(keep);
            frame.pack();
        } else {
            content.revalidate();
        }
        content.repaint();
        return c;
    }
}
