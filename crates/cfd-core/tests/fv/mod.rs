mod api;
mod cavity;
mod failure;
mod mass;
mod multigrid;
mod poiseuille;
mod taylor_green;
