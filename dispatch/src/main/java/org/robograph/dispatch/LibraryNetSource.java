package org.robograph.dispatch;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;

/** Nets from folders then the built-in library; a file changed on disk is picked up for the next run. */
public final class LibraryNetSource implements NetSource {
    private final NetLibrary library;

    public LibraryNetSource(NetLibrary library) {
        this.library = library;
    }

    public static LibraryNetSource of(List<Path> folders) {
        return new LibraryNetSource(folders.isEmpty() ? NetLibrary.builtIn() : NetLibrary.of(folders));
    }

    public NetLibrary library() {
        return library;
    }

    @Override
    public Optional<PetriNet> find(String name) {
        return library.find(name);
    }
}
