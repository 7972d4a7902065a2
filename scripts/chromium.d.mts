export declare const CHROMIUM_ARGS: string[];
export declare const INSTALL_COMMAND: string;
export declare function findChromium(env?: NodeJS.ProcessEnv): string | null;
export declare function missingChromiumMessage(): string;
