package org.robograph.ide.editor.document;

/** One undoable edit of a {@link NetDocument}; {@link #revert} exactly undoes {@link #apply}. */
public interface EditCommand {
    void apply(NetDocument doc);

    void revert(NetDocument doc);

    /** For menus: "Undo " + description. */
    String description();
}
