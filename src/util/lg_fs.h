/* lg_fs.h - small file-system helpers shared by the run outputs and the studies. */
#ifndef LG_FS_H
#define LG_FS_H

/* mkdir -p: create path and its missing parents. 0 on success, -1 (errno set). */
int lg_mkdir_p(const char *path);

#endif
