package org.robograph.jipc.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * A bounded, seeded mutation fuzz of the frame decoder and op parser that runs in every build (Jazzer's
 * coverage-guided mode needs {@code JAZZER_FUZZ=1}; its regression mode only replays the seeds): 20,000
 * mutants of the seed corpus — bit flips, byte changes, truncation, splices, length-prefix edits — must
 * each satisfy {@link FrameFuzzTest#checkOne}. A failure prints the seed and the mutant index to replay it.
 */
class FrameMutationTest {
    private static final Path SEEDS = Path.of("src/test/resources/org/robograph/jipc/protocol/FrameFuzzTestInputs"
            + "/decoderAndParserNeverFailOtherThanByProtocolErrors");
    private static final long SEED = 0x5eed_1381L;
    private static final int MUTANTS = 20_000;
    private static final String JSON_PUNCTUATION = "{}[]\":,\\\u0000";

    @Test
    void twentyThousandMutantsOfTheSeedCorpusOnlyEverFailAsProtocolErrors() throws IOException {
        List<byte[]> corpus;
        try (Stream<Path> files = Files.list(SEEDS)) {
            corpus = files.sorted().map(FrameMutationTest::read).toList();
        }
        assertThat(corpus).hasSizeGreaterThan(10);
        Random random = new Random(SEED);
        for (int i = 0; i < MUTANTS; i++) {
            byte[] mutant = mutate(corpus.get(random.nextInt(corpus.size())), corpus, random);
            try {
                FrameFuzzTest.checkOne(mutant);
            } catch (AssertionError | RuntimeException e) {
                throw new AssertionError("mutant " + i + " of seed " + Long.toHexString(SEED) + " failed", e);
            }
        }
    }

    private static byte[] read(Path p) {
        try {
            return Files.readAllBytes(p);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    private static byte[] mutate(byte[] seed, List<byte[]> corpus, Random random) {
        byte[] b = seed.clone();
        int edits = 1 + random.nextInt(4);
        for (int e = 0; e < edits && b.length > 0; e++) {
            int at = random.nextInt(b.length);
            switch (random.nextInt(6)) {
                case 0 -> b[at] ^= (byte) (1 << random.nextInt(8));
                case 1 -> b[at] = (byte) random.nextInt(256);
                case 2 -> b = Arrays.copyOf(b, at);
                case 3 -> {
                    byte[] other = corpus.get(random.nextInt(corpus.size()));
                    byte[] spliced = Arrays.copyOf(b, at + other.length);
                    System.arraycopy(other, 0, spliced, at, other.length);
                    b = spliced;
                }
                case 4 -> b[at] = (byte) JSON_PUNCTUATION.charAt(random.nextInt(JSON_PUNCTUATION.length()));
                default -> {
                    if (b.length >= 4) {
                        b[random.nextInt(4)] = (byte) random.nextInt(256);
                    }
                }
            }
        }
        return b;
    }
}
